#include "footholds/gait_library.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/tool.hpp"

#ifndef STRIDE_GAIT_INSTALL_DIR
#define STRIDE_GAIT_INSTALL_DIR ""
#endif
#ifndef STRIDE_GAIT_SOURCE_DIR
#define STRIDE_GAIT_SOURCE_DIR ""
#endif

namespace stride::footholds {

namespace fs = std::filesystem;

namespace {

gait::GaitPattern readGaitFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw tool::ToolError(tool::kExitNoInput, "cannot read gait file " + path);
  std::stringstream text;
  text << in.rdbuf();
  try {
    return gait::parseGaitPattern(text.str());
  } catch (const gait::GaitFormatError& e) {
    throw tool::ToolError(tool::kExitDataError, "gait file " + path + ": " + e.what());
  }
}

bool isFileName(const std::string& gait) {
  return gait.find('/') != std::string::npos ||
         (gait.size() > 5 && gait.compare(gait.size() - 5, 5, ".yaml") == 0);
}

}  // namespace

std::string defaultGaitDirectory() {
  for (const char* dir : {STRIDE_GAIT_INSTALL_DIR, STRIDE_GAIT_SOURCE_DIR}) {
    std::error_code ec;
    if (dir[0] != '\0' && fs::is_directory(dir, ec)) return dir;
  }
  return {};
}

GaitLibrary loadGaits(const std::string& directory, const std::string& gait) {
  GaitLibrary library;
  if (!directory.empty()) {
    std::error_code ec;
    if (!fs::is_directory(directory, ec)) {
      throw tool::ToolError(tool::kExitNoInput, "cannot read gait directory " + directory);
    }
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(directory, ec)) {
      if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) {
      gait::GaitPattern g = readGaitFile(f);
      for (const gait::GaitPattern& other : library.gaits) {
        if (other.name == g.name) {
          throw tool::UsageError("gait file " + f + ": a second gait named '" + g.name + "'");
        }
      }
      library.gaits.push_back(std::move(g));
    }
  }
  if (isFileName(gait)) {
    gait::GaitPattern g = readGaitFile(gait);
    library.initial = g.name;
    const auto same = std::find_if(library.gaits.begin(), library.gaits.end(),
                                   [&](const gait::GaitPattern& o) { return o.name == g.name; });
    if (same != library.gaits.end()) {
      *same = std::move(g);
    } else {
      library.gaits.push_back(std::move(g));
    }
    return library;
  }
  library.initial = gait;
  const bool known = std::any_of(library.gaits.begin(), library.gaits.end(),
                                 [&](const gait::GaitPattern& o) { return o.name == gait; });
  if (!known) {
    std::string names;
    for (const gait::GaitPattern& g : library.gaits) names += (names.empty() ? "" : ", ") + g.name;
    throw tool::UsageError("--gait " + gait + ": no such gait in " +
                           (directory.empty() ? std::string("(no gait directory)") : directory) +
                           (names.empty() ? "" : " (gaits: " + names + ")"));
  }
  return library;
}

std::vector<gait::GaitPattern> gaitsForLegs(const GaitLibrary& library, int legs,
                                            const robot::RobotParameters& robot) {
  std::vector<gait::GaitPattern> gaits;
  for (const gait::GaitPattern& g : library.gaits) {
    if (g.legCount() == legs) {
      gaits.push_back(g);
      gaits.back().cycle_time = robot::scaledCycleTime(robot, g.cycle_time);
    } else if (g.name == library.initial) {
      throw tool::ToolError(tool::kExitDataError,
                            "gait " + g.name + " has " + std::to_string(g.legCount()) +
                                " legs, the robot of the stream " + std::to_string(legs));
    }
  }
  return gaits;
}

}  // namespace stride::footholds
