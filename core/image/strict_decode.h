// Strict image decoding: OpenCV decodes what it can of a truncated or corrupt JPEG and says
// nothing (libjpeg only warns), so a damaged frame would silently enter a descriptor. Every
// encoded image is checked here first; any defect is an error naming the file.
#pragma once

#include <string>
#include <string_view>

namespace hribench::image {

// Throws hribench::Error "<path>: <what is wrong>" unless `bytes` is a complete, intact JPEG or
// PNG: JPEG is decoded by libjpeg with every warning ("Corrupt JPEG data", "Premature end of JPEG
// file") treated as an error; PNG chunks are walked to IEND with each chunk's CRC checked. A
// 0-byte file and an unknown signature are errors too.
void ValidateEncodedImage(std::string_view bytes, const std::string& path);

}  // namespace hribench::image
