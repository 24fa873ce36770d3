// frames mcap: a record as an MCAP file for Foxglove (lib/viz/foxglove.hpp lists the channels;
// lib/viz/mcap_writer.hpp writes the container). Reads the frames in order, writes one file.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "frames.hpp"
#include "stride/io/schema.hpp"
#include "stride/viz/foxglove.hpp"
#include "stride/viz/mcap_writer.hpp"

namespace stride::frames {

void addMcap(tool::Tool& t) {
  struct Options {
    std::string output;
    std::string compression = "zstd";
  };
  auto o = std::make_shared<Options>();
  auto& cmd = t.command("mcap",
                        "Write the frames as an MCAP file for Foxglove: every frame, robot "
                        "transforms, terrain, map, footholds, plans (frames(1), MCAP)");
  cmd.options()
      .add("-o,--output", o->output, "The MCAP file to write")
      ->required()
      ->type_name("FILE");
  cmd.options().add("--compression", o->compression, "Compression of the MCAP chunks", "",
                    {"zstd", "lz4", "none"});
  cmd.run([o](tool::Context& ctx) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(o->output.c_str(), "wb"),
                                                         &std::fclose);
    if (file == nullptr) {
      throw tool::ToolError(tool::kExitIoError,
                            "cannot write " + o->output + ": " + std::strerror(errno));
    }
    bool failed = false;
    viz::McapOptions options;
    options.compression = o->compression == "zstd"  ? viz::McapCompression::kZstd
                          : o->compression == "lz4" ? viz::McapCompression::kLz4
                                                    : viz::McapCompression::kNone;
    viz::McapWriter writer(
        [&](std::span<const std::uint8_t> bytes) {
          failed |= std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size();
        },
        options);
    viz::FoxgloveExport fox(writer);
    // The reader has checked every frame; what add() may still reject is a robot model that
    // lib/robot cannot build (malformed input too, named like frames report names it).
    std::uint64_t index = 0;
    ctx.forEachFrame([&](const io::Frame& f) {
      try {
        fox.add(f);
      } catch (const std::runtime_error& e) {
        throw tool::ToolError(tool::kExitDataError, std::string(io::payloadName(f.type())) +
                                                        " frame " + std::to_string(index) + ": " +
                                                        e.what());
      }
      ++index;
    });
    writer.finish();
    if (std::fclose(file.release()) != 0 || failed)
      throw tool::ToolError(tool::kExitIoError, "cannot write " + o->output);
  });
}

}  // namespace stride::frames
