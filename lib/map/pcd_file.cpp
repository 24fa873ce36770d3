#include "stride/map/pcd_file.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

namespace stride::map {

namespace {

// PCL 1.13's PCDReader dereferences the first field of a header that names none: an empty
// file, a foreign one, or one whose header stops (PCL stops at the first line it does not know)
// before FIELDS crashes the process (fixed upstream after 1.13, PCL pull request 5855). So the
// header is read here first, line by line as PCL reads it (keywords matched by prefix, blank
// lines and # comments skipped): it must name x, y and z in FIELDS before it reaches DATA.
//
// PCL also allocates WIDTH x HEIGHT points before it reads any data: a 200-byte
// file claiming a billion points asked for 12 GB. No encoding holds a point in less than
// 1/kMaxPointsPerByte bytes (ASCII needs a digit per field, binary point_step bytes, LZF expands
// at most ~90 times), so a header that claims more points than that is refused here.
constexpr double kMaxPointsPerByte = 128.0;

void checkHeader(const std::string& path) {
  static constexpr const char* kKeys[] = {"VERSION", "SIZE",   "TYPE",   "COUNT",
                                          "WIDTH",   "HEIGHT", "POINTS", "VIEWPOINT"};
  const auto starts = [](const std::string& word, const char* key) {
    return word.rfind(key, 0) == 0;
  };
  std::ifstream in(path, std::ios::binary);
  std::string line;
  bool x = false, y = false, z = false;
  // Values on the FIELDS, SIZE, TYPE and COUNT lines: PCL indexes the others by the fields
  // without checking their counts (a header without SIZE and TYPE was a use after free in
  // PCDReader::read).
  int fields = 0, sizes = -1, types = -1, counts = -1;
  const auto values = [](std::istringstream& w) {
    int k = 0;
    for (std::string v; w >> v;) ++k;
    return k;
  };
  double width = 0.0, height = 1.0, points = 0.0;  // as PCL defaults them
  std::error_code ec;
  const double bytes = static_cast<double>(std::filesystem::file_size(path, ec));
  // Checked after every WIDTH, HEIGHT and POINTS line.
  const auto checkClaim = [&] {
    const double claimed = std::max(width * height, points);
    if (!ec && claimed > kMaxPointsPerByte * bytes) {
      char count[32];  // %.0f: a claim may be far beyond any integer type
      std::snprintf(count, sizeof count, "%.0f", claimed);
      throw std::runtime_error("PCD file '" + path + "': its header claims " + count +
                               " points, more than its " +
                               std::to_string(static_cast<long long>(bytes)) + " bytes can hold");
    }
  };
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream words(line);
    std::string key;
    if (!(words >> key) || key[0] == '#') continue;
    if (starts(key, "DATA")) {
      if (!(x && y && z)) break;
      // Anything else (a line with NUL bytes in it) PCL does not take for the end of the
      // header: it read on, past what this check saw.
      if (sizes != fields || types != fields || (counts != -1 && counts != fields)) {
        throw std::runtime_error("PCD file '" + path + "': line " + std::to_string(n) +
                                 ": SIZE and TYPE (and COUNT) need one value per field of FIELDS");
      }
      std::string type;
      words >> type;
      if (key != "DATA" || (type != "ascii" && type != "binary" && type != "binary_compressed")) {
        throw std::runtime_error("PCD file '" + path + "': line " + std::to_string(n) +
                                 ": DATA must be ascii, binary or binary_compressed");
      }
      return;
    }
    // Read as PCL reads them (unsigned integers); anything else PCL rejects itself.
    const auto number = [&](double& value) {
      double v = 0.0;
      if (words >> v && v >= 0.0) value = v;
      checkClaim();
    };
    // PCL reads SIZE and COUNT as unsigned numbers without checking them: COUNT -1 made its
    // binary reader run off the file (SEGV), COUNT 0 ran the PCD fuzz target out of memory.
    if (starts(key, "TYPE")) {
      types = values(words);
      continue;
    }
    if (starts(key, "SIZE") || starts(key, "COUNT")) {
      const bool size = starts(key, "SIZE");
      (size ? sizes : counts) = 0;
      for (std::string v; words >> v;) {
        const bool digits =
            !v.empty() && v.size() <= 7 &&
            std::all_of(v.begin(), v.end(), [](char c) { return c >= '0' && c <= '9'; });
        const long value = digits ? std::stol(v) : -1;
        const bool ok = size ? (value == 1 || value == 2 || value == 4 || value == 8)
                             : (value >= 1 && value <= 1000000);
        ++(size ? sizes : counts);
        if (!ok) {
          throw std::runtime_error("PCD file '" + path + "': line " + std::to_string(n) + ": " +
                                   (size ? "SIZE values must be 1, 2, 4 or 8"
                                         : "COUNT values must be whole numbers from 1 to 1000000"));
        }
      }
      continue;
    }
    if (starts(key, "WIDTH")) number(width);
    if (starts(key, "HEIGHT")) number(height);
    if (starts(key, "POINTS")) number(points);
    if (starts(key, "FIELDS") || starts(key, "COLUMNS")) {
      for (std::string f; words >> f;) {
        ++fields;
        x |= f == "x";
        y |= f == "y";
        z |= f == "z";
      }
      continue;
    }
    if (std::none_of(std::begin(kKeys), std::end(kKeys),
                     [&](const char* k) { return starts(key, k); })) {
      std::string shown = key.substr(0, 16);
      for (char& c : shown) c = (c >= ' ' && c <= '~') ? c : '?';  // one printable line
      throw std::runtime_error("PCD file '" + path + "': line " + std::to_string(n) +
                               " is not a header line (" + shown + ")");
    }
  }
  throw std::runtime_error("PCD file '" + path + "' has no x, y, z fields before DATA");
}

}  // namespace

PcdCloud readPcdFile(const std::string& path) {
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int version = 0;
  // Checked here so a missing file gives our message only (PCL's reader would also print one).
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error("cannot read PCD file '" + path + "': no such file");
  }
  checkHeader(path);
  int read = -1;
  try {
    // PCL prints its own complaints about a malformed file on stderr; the caller reports the
    // error once (tools print one line per error), so PCL is quiet while it reads.
    struct Quiet {
      pcl::console::VERBOSITY_LEVEL level = pcl::console::getVerbosityLevel();
      Quiet() { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }
      ~Quiet() { pcl::console::setVerbosityLevel(level); }
    } quiet;
    pcl::PCDReader reader;
    read = reader.read(path, blob, origin, orientation, version);
  } catch (const std::exception& e) {  // PCL 1.13 throws on some malformed headers
    throw std::runtime_error("cannot read PCD file '" + path + "': not a valid PCD file (" +
                             e.what() + ")");
  }
  if (read < 0) {
    throw std::runtime_error("cannot read PCD file '" + path + "': not a valid PCD file");
  }
  // x, y, z read from the blob by offset, as float32 or float64 (pcl::fromPCLPointCloud2 would
  // take only float32 and only warn, on stderr, about a field of another type).
  const pcl::PCLPointField* fields[3] = {nullptr, nullptr, nullptr};
  for (const auto& f : blob.fields) {
    for (int a = 0; a < 3; ++a) {
      if (f.name == std::string(1, static_cast<char>('x' + a))) fields[a] = &f;
    }
  }
  for (const pcl::PCLPointField* f : fields) {
    if (f == nullptr) throw std::runtime_error("PCD file '" + path + "' has no x, y, z fields");
    const std::size_t size = f->datatype == pcl::PCLPointField::FLOAT64 ? 8 : 4;
    if ((f->datatype != pcl::PCLPointField::FLOAT32 &&
         f->datatype != pcl::PCLPointField::FLOAT64) ||
        f->count < 1 || std::size_t{f->offset} + size > blob.point_step) {
      throw std::runtime_error("PCD file '" + path + "': field " + f->name +
                               " is not a float32 or float64 number");
    }
  }
  // A PCD's data is its points back to back (organized clouds row by row), point_step each.
  const std::size_t count = std::size_t{blob.width} * blob.height;
  if (blob.data.size() < count * blob.point_step) {
    throw std::runtime_error("PCD file '" + path + "': fewer data bytes than its points need");
  }
  PcdCloud out;
  out.points.resize(3, static_cast<Eigen::Index>(count));
  Eigen::Index n = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* point = blob.data.data() + i * blob.point_step;
    Eigen::Vector3f p;
    for (int a = 0; a < 3; ++a) {
      if (fields[a]->datatype == pcl::PCLPointField::FLOAT64) {
        double v;
        std::memcpy(&v, point + fields[a]->offset, sizeof v);
        p[a] = static_cast<float>(v);
      } else {
        std::memcpy(&p[a], point + fields[a]->offset, sizeof(float));
      }
    }
    if (p.allFinite()) out.points.col(n++) = p;  // no return (organized clouds): dropped
  }
  out.points.conservativeResize(3, n);
  out.viewpoint = Isometry3::Identity();
  out.viewpoint.linear() = orientation.cast<double>().normalized().toRotationMatrix();
  out.viewpoint.translation() = origin.head<3>().cast<double>();
  return out;
}

}  // namespace stride::map
