// `clraster render --frames A:B -o out/f-%04d.png --video out.mp4`: the
// finished frames encoded by ffmpeg (H.264, yuv420p), written under a
// temporary name beside the target and renamed only when ffmpeg succeeded,
// so a failed encode leaves any old video as it was.
#pragma once

#include <filesystem>
#include <string>

namespace clr::sequence {

// Frames first..last (every one, in order) of `pattern` (printf style, as
// ffmpeg's image2 reader takes it) at `fps` into `out`. Throws
// std::runtime_error with one line when ffmpeg is missing or fails.
void encode_video(const std::string& pattern, int first, int last, double fps, const std::filesystem::path& out);

} // namespace clr::sequence
