#include "core/image/strict_decode.h"

#include <jpeglib.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "core/util/error.h"

namespace hribench::image {

namespace {

struct JpegErr {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {0};
};

void JpegFail(j_common_ptr c) {
  auto* e = reinterpret_cast<JpegErr*>(c->err);
  (*c->err->format_message)(c, e->message);
  std::longjmp(e->jump, 1);
}

// Level -1 is a warning (corrupt or truncated data that libjpeg papers over): an error here.
void JpegMessage(j_common_ptr c, int level) {
  if (level < 0) JpegFail(c);
}

void ValidateJpeg(std::string_view bytes, const std::string& path) {
  jpeg_decompress_struct cinfo;
  JpegErr err;
  cinfo.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = JpegFail;
  err.mgr.emit_message = JpegMessage;
  std::vector<JSAMPLE> row;
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&cinfo);
    throw Error(StrCat(path, ": corrupt or truncated JPEG (", err.message, ")"));
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()),
               static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&cinfo, TRUE);
  jpeg_start_decompress(&cinfo);
  row.resize(static_cast<size_t>(cinfo.output_width) * cinfo.output_components);
  JSAMPROW rows[1] = {row.data()};
  while (cinfo.output_scanline < cinfo.output_height) jpeg_read_scanlines(&cinfo, rows, 1);
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
}

uint32_t Be32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

void ValidatePng(std::string_view bytes, const std::string& path) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const size_t n = bytes.size();
  size_t pos = 8;
  bool first = true;
  for (;;) {
    if (pos + 12 > n)
      throw Error(StrCat(path, ": truncated PNG (ends at byte ", n, " before the IEND chunk)"));
    const uint32_t len = Be32(p + pos);
    const std::string type(reinterpret_cast<const char*>(p + pos + 4), 4);
    if (len > n || pos + 12 + len > n)
      throw Error(StrCat(path, ": truncated PNG (chunk ", type, " at byte ", pos, " needs ", len,
                         " bytes, the file ends at byte ", n, ")"));
    if (first && type != "IHDR")
      throw Error(StrCat(path, ": corrupt PNG (first chunk is '", type, "', expected IHDR)"));
    first = false;
    const uLong crc = crc32(crc32(0L, Z_NULL, 0), p + pos + 4, 4 + len);
    if (crc != Be32(p + pos + 8 + len))
      throw Error(
          StrCat(path, ": corrupt PNG (CRC mismatch in chunk ", type, " at byte ", pos, ")"));
    pos += 12 + len;
    if (type == "IEND") return;
  }
}

}  // namespace

void ValidateEncodedImage(std::string_view bytes, const std::string& path) {
  static const char kPng[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  if (bytes.empty())
    throw Error(StrCat(path, ": empty file (0 bytes); expected a JPEG or PNG image"));
  if (bytes.size() >= 8 && bytes.compare(0, 8, std::string_view(kPng, 8)) == 0)
    return ValidatePng(bytes, path);
  if (bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
      static_cast<unsigned char>(bytes[1]) == 0xD8 && static_cast<unsigned char>(bytes[2]) == 0xFF)
    return ValidateJpeg(bytes, path);
  throw Error(
      StrCat(path, ": not a JPEG or PNG image (unknown signature, ", bytes.size(), " bytes)"));
}

}  // namespace hribench::image
