// What ffprobe, a reader independent of the writer, finds in a video file: the first video
// stream's codec, size and number of decoded frames.
#pragma once

#include <sstream>
#include <string>

#include "common/run_command.h"

namespace wg::testing {

struct VideoProbe {
  bool ok = false;  // ffprobe ran and found a video stream
  std::string codec;
  int width = 0, height = 0, frames = 0;
  std::string output;  // what ffprobe printed, for failure messages
};

inline VideoProbe ProbeVideo(const std::string& path) {
  const CommandResult r = RunCommand(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of default=noprint_wrappers=1 '" +
      path + "' 2>&1");
  VideoProbe p;
  p.output = r.output;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "codec_name") p.codec = value;
    if (key == "width") p.width = std::stoi(value);
    if (key == "height") p.height = std::stoi(value);
    if (key == "nb_read_frames") p.frames = std::stoi(value);
  }
  p.ok = r.code == 0 && !p.codec.empty();
  return p;
}

}  // namespace wg::testing
