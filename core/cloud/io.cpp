#include "core/cloud/io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/util/error.h"
#include "core/util/fs.h"

namespace hribench::cloud {

namespace {

std::string Stem(const std::string& label) { return std::filesystem::path(label).stem().string(); }

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Line-oriented tokenizer for the ASCII formats: '#' comments, any whitespace, 1-based lines.
class LineReader {
 public:
  LineReader(std::string_view data, const std::string& label) : data_(data), label_(label) {}
  // Tokens of the next non-empty line; false at end of data.
  bool Next(std::vector<std::string_view>* tokens) {
    tokens->clear();
    while (pos_ < data_.size()) {
      size_t end = data_.find('\n', pos_);
      if (end == std::string_view::npos) end = data_.size();
      std::string_view line = data_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      const size_t hash = line.find('#');
      if (hash != std::string_view::npos) line = line.substr(0, hash);
      Split(line, tokens);
      if (!tokens->empty()) return true;
    }
    return false;
  }
  static void Split(std::string_view line, std::vector<std::string_view>* tokens) {
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      size_t j = i;
      while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
      if (j > i) tokens->push_back(line.substr(i, j - i));
      i = j;
    }
  }
  int line() const { return line_; }
  size_t pos() const { return pos_; }
  [[noreturn]] void Fail(const std::string& what) const {
    throw Error(StrCat(label_, ":", line_, ": ", what));
  }
  double Real(std::string_view tok, const char* what) const {
    if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
    double v = 0.0;
    const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (r.ec != std::errc() || r.ptr != tok.data() + tok.size()) {
      Fail(StrCat(what, ": expected a number, got '", tok, "'"));
    }
    return v;
  }
  long long Int(std::string_view tok, const char* what) const {
    if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
    long long v = 0;
    const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (r.ec != std::errc() || r.ptr != tok.data() + tok.size()) {
      Fail(StrCat(what, ": expected an integer, got '", tok, "'"));
    }
    return v;
  }

 private:
  std::string_view data_;
  const std::string& label_;
  size_t pos_ = 0;
  int line_ = 0;
};

// Vertices and polygons as read, before NaN removal.
struct RawMesh {
  std::vector<Eigen::Vector3f> v, n;
  std::vector<Rgb> c;
  std::vector<int> poly_start;  // offsets into poly_idx; poly_start.back() == poly_idx.size()
  std::vector<int> poly_idx;
};

// Drops non-finite vertices (remapping indices) and fans polygons into triangles.
void Finish(RawMesh& raw, MeshReadResult* out) {
  const size_t nv = raw.v.size();
  HRIBENCH_CHECK(raw.n.empty() || raw.n.size() == nv);
  HRIBENCH_CHECK(raw.c.empty() || raw.c.size() == nv);
  std::vector<int> remap(nv, -1);
  Mesh& m = out->mesh;
  m.vertices.reserve(nv);
  m.faces.reserve(raw.poly_start.size());
  for (size_t i = 0; i < nv; ++i) {
    if (!raw.v[i].allFinite()) {
      ++out->dropped_nan;
      continue;
    }
    remap[i] = static_cast<int>(m.vertices.size());
    m.vertices.push_back(raw.v[i]);
    if (!raw.n.empty()) out->normals.push_back(raw.n[i]);
    if (!raw.c.empty()) m.vertex_colors.push_back(raw.c[i]);
  }
  for (size_t p = 0; p + 1 < raw.poly_start.size(); ++p) {
    const int b = raw.poly_start[p], e = raw.poly_start[p + 1];
    for (int k = b + 1; k + 1 < e; ++k) {
      const int a = remap[raw.poly_idx[b]], bb = remap[raw.poly_idx[k]],
                c = remap[raw.poly_idx[k + 1]];
      if (a < 0 || bb < 0 || c < 0 || a == bb || bb == c || a == c) {
        ++out->dropped_faces;
        continue;
      }
      m.faces.emplace_back(a, bb, c);
    }
  }
}

void AppendF(std::string* s, const char* fmt, double a) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, fmt, a);
  s->append(buf, static_cast<size_t>(n));
}

}  // namespace

// ------------------------------------------------------------------------------------------ OFF

MeshReadResult ParseOff(std::string_view data, const std::string& label) {
  MeshReadResult out;
  out.mesh.name = Stem(label);
  LineReader r(data, label);
  std::vector<std::string_view> t;
  if (!r.Next(&t)) r.Fail("empty file, expected an OFF header");
  // Header keyword: [ST][C][N][4]OFF; counts may follow on the same line.
  std::string head(t[0]);
  bool colors = false, normals = false;
  size_t first_count = 1;
  if (head.size() >= 3 && head.compare(head.size() - 3, 3, "OFF") == 0) {
    const std::string prefix = head.substr(0, head.size() - 3);
    for (char c : prefix) {
      if (c == 'C')
        colors = true;
      else if (c == 'N')
        normals = true;
      else if (c == 'S' || c == 'T')
        r.Fail(StrCat("header '", head, "': texture coordinates not supported"));
      else
        r.Fail(StrCat("header '", head, "': expected OFF, COFF, NOFF or CNOFF"));
    }
  } else {
    r.Fail(StrCat("expected an OFF header (OFF, COFF, NOFF), got '", t[0], "'"));
  }
  out.format = Lower(head);
  if (t.size() == first_count) {
    if (!r.Next(&t)) r.Fail("missing vertex/face counts");
    first_count = 0;
  }
  if (t.size() - first_count < 2) r.Fail("expected 'nvertices nfaces [nedges]'");
  const long long nv = r.Int(t[first_count], "vertex count");
  const long long nf = r.Int(t[first_count + 1], "face count");
  if (nv < 0 || nf < 0) r.Fail("negative vertex or face count");
  // Each vertex needs at least 6 bytes ("0 0 0\n"), each face at least 8: bounds reserve().
  if (static_cast<size_t>(nv) > data.size() / 6 + 1 ||
      static_cast<size_t>(nf) > data.size() / 8 + 1) {
    r.Fail(StrCat("counts ", nv, " vertices / ", nf, " faces exceed what the file (", data.size(),
                  " bytes) can hold"));
  }
  RawMesh raw;
  raw.v.reserve(static_cast<size_t>(nv));
  for (long long i = 0; i < nv; ++i) {
    if (!r.Next(&t)) r.Fail(StrCat("truncated: expected ", nv, " vertices, got ", i));
    const size_t need = 3 + (normals ? 3 : 0) + (colors ? 3 : 0);
    if (t.size() < need)
      r.Fail(StrCat("vertex ", i, ": expected ", need, " values, got ", t.size()));
    raw.v.emplace_back(r.Real(t[0], "x"), r.Real(t[1], "y"), r.Real(t[2], "z"));
    size_t k = 3;
    if (normals) {
      raw.n.emplace_back(r.Real(t[3], "nx"), r.Real(t[4], "ny"), r.Real(t[5], "nz"));
      k = 6;
    }
    if (colors) {
      double c[3];
      bool is_float = false;
      for (int j = 0; j < 3; ++j) {
        c[j] = r.Real(t[k + j], "colour");
        if (t[k + j].find_first_of(".eE") != std::string_view::npos) is_float = true;
      }
      Rgb rgb;
      for (int j = 0; j < 3; ++j) {
        const double s = is_float ? c[j] * 255.0 : c[j];
        rgb[j] =
            static_cast<uint8_t>(std::clamp(std::lround(std::isfinite(s) ? s : 0.0), 0L, 255L));
      }
      raw.c.push_back(rgb);
    }
  }
  raw.poly_start.push_back(0);
  for (long long f = 0; f < nf; ++f) {
    if (!r.Next(&t)) r.Fail(StrCat("truncated: expected ", nf, " faces, got ", f));
    const long long k = r.Int(t[0], "face size");
    if (k < 3) r.Fail(StrCat("face ", f, ": expected at least 3 vertices, got ", k));
    if (static_cast<long long>(t.size()) - 1 < k) {
      r.Fail(StrCat("face ", f, ": expected ", k, " indices, got ", t.size() - 1));
    }
    for (long long j = 1; j <= k; ++j) {
      const long long idx = r.Int(t[j], "vertex index");
      if (idx < 0 || idx >= nv) {
        r.Fail(StrCat("face ", f, ": vertex index ", idx, " out of range [0, ", nv, ")"));
      }
      raw.poly_idx.push_back(static_cast<int>(idx));
    }
    raw.poly_start.push_back(static_cast<int>(raw.poly_idx.size()));
  }
  Finish(raw, &out);
  return out;
}

MeshReadResult ReadOff(const std::string& path) { return ParseOff(ReadFile(path), path); }

std::string FormatOff(const Mesh& mesh) {
  const bool colors = !mesh.vertex_colors.empty();
  std::string s = colors ? "COFF\n" : "OFF\n";
  s += StrCat(mesh.vertices.size(), " ", mesh.faces.size(), " 0\n");
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    AppendF(&s, "%.9g", v.x());
    AppendF(&s, " %.9g", v.y());
    AppendF(&s, " %.9g", v.z());
    if (colors) {
      const Rgb& c = mesh.vertex_colors[i];
      s += StrCat(" ", int(c[0]), " ", int(c[1]), " ", int(c[2]), " 255");
    }
    s += '\n';
  }
  for (const auto& f : mesh.faces) s += StrCat("3 ", f[0], " ", f[1], " ", f[2], "\n");
  return s;
}

void WriteOff(const std::string& path, const Mesh& mesh) { WriteFileAtomic(path, FormatOff(mesh)); }

// ------------------------------------------------------------------------------------------ PLY

namespace {

enum class PlyType { kI8, kU8, kI16, kU16, kI32, kU32, kF32, kF64 };

bool ParsePlyType(std::string_view s, PlyType* t) {
  static const std::pair<const char*, PlyType> kNames[] = {
      {"char", PlyType::kI8},    {"int8", PlyType::kI8},     {"uchar", PlyType::kU8},
      {"uint8", PlyType::kU8},   {"short", PlyType::kI16},   {"int16", PlyType::kI16},
      {"ushort", PlyType::kU16}, {"uint16", PlyType::kU16},  {"int", PlyType::kI32},
      {"int32", PlyType::kI32},  {"uint", PlyType::kU32},    {"uint32", PlyType::kU32},
      {"float", PlyType::kF32},  {"float32", PlyType::kF32}, {"double", PlyType::kF64},
      {"float64", PlyType::kF64}};
  for (const auto& [name, type] : kNames) {
    if (s == name) {
      *t = type;
      return true;
    }
  }
  return false;
}

size_t PlyTypeSize(PlyType t) {
  switch (t) {
    case PlyType::kI8:
    case PlyType::kU8:
      return 1;
    case PlyType::kI16:
    case PlyType::kU16:
      return 2;
    case PlyType::kI32:
    case PlyType::kU32:
    case PlyType::kF32:
      return 4;
    case PlyType::kF64:
      return 8;
  }
  return 1;
}

bool IsIntegral(PlyType t) { return t != PlyType::kF32 && t != PlyType::kF64; }

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::kU8;
  PlyType type = PlyType::kF32;
};
struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> props;
  int line = 0;
};

// Binary cursor with byte offsets in messages.
class ByteReader {
 public:
  ByteReader(std::string_view data, size_t pos, bool big_endian, const std::string& label)
      : d_(data), pos_(pos), big_(big_endian), label_(label) {}
  double Read(PlyType t, const char* what) {
    const size_t n = PlyTypeSize(t);
    if (pos_ + n > d_.size()) {
      throw Error(StrCat(label_, ": byte ", pos_, ": truncated while reading ", what, " (file has ",
                         d_.size(), " bytes)"));
    }
    unsigned char b[8];
    std::memcpy(b, d_.data() + pos_, n);
    if (big_) std::reverse(b, b + n);
    pos_ += n;
    switch (t) {
      case PlyType::kI8: {
        int8_t v;
        std::memcpy(&v, b, 1);
        return v;
      }
      case PlyType::kU8:
        return b[0];
      case PlyType::kI16: {
        int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case PlyType::kU16: {
        uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case PlyType::kI32: {
        int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::kU32: {
        uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::kF32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::kF64: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
    return 0.0;
  }
  size_t pos() const { return pos_; }
  size_t remaining() const { return d_.size() - pos_; }
  [[noreturn]] void Fail(size_t at, const std::string& what) const {
    throw Error(StrCat(label_, ": byte ", at, ": ", what));
  }

 private:
  std::string_view d_;
  size_t pos_;
  bool big_;
  const std::string& label_;
};

}  // namespace

const char* PlyFormatName(PlyFormat f) {
  switch (f) {
    case PlyFormat::kAscii:
      return "ascii";
    case PlyFormat::kBinaryLittleEndian:
      return "binary_little_endian";
    case PlyFormat::kBinaryBigEndian:
      return "binary_big_endian";
  }
  return "?";
}

PlyFormat ParsePlyFormat(const std::string& name) {
  for (PlyFormat f :
       {PlyFormat::kAscii, PlyFormat::kBinaryLittleEndian, PlyFormat::kBinaryBigEndian}) {
    if (name == PlyFormatName(f)) return f;
  }
  throw Error(
      StrCat("PLY format: expected one of ascii, binary_little_endian, binary_big_endian, got '",
             name, "'"));
}

MeshReadResult ParsePly(std::string_view data, const std::string& label) {
  MeshReadResult out;
  out.mesh.name = Stem(label);
  // Header: line-based ASCII up to and including "end_header\n".
  LineReader r(data, label);
  std::vector<std::string_view> t;
  if (!r.Next(&t) || t[0] != "ply") r.Fail("expected 'ply' magic on the first line");
  std::string format;
  std::vector<PlyElement> elements;
  bool ended = false;
  while (r.Next(&t)) {
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") {
      ended = true;
      break;
    }
    if (t[0] == "format") {
      if (t.size() < 2) r.Fail("format: expected ascii, binary_little_endian or binary_big_endian");
      format = std::string(t[1]);
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
        r.Fail(StrCat("format: expected ascii, binary_little_endian or binary_big_endian, got '",
                      format, "'"));
      }
    } else if (t[0] == "element") {
      if (t.size() < 3) r.Fail("element: expected 'element NAME COUNT'");
      PlyElement e;
      e.name = std::string(t[1]);
      e.count = r.Int(t[2], "element count");
      e.line = r.line();
      if (e.count < 0) r.Fail("element count: expected >= 0");
      for (const auto& prev : elements) {
        if (prev.name == e.name)
          r.Fail(StrCat("element ", e.name, " declared twice (first on line ", prev.line, ")"));
      }
      elements.push_back(e);
    } else if (t[0] == "property") {
      if (elements.empty()) r.Fail("property before any element");
      PlyProperty p;
      if (t.size() >= 2 && t[1] == "list") {
        if (t.size() < 5)
          r.Fail("property list: expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
        p.is_list = true;
        if (!ParsePlyType(t[2], &p.count_type) || !IsIntegral(p.count_type)) {
          r.Fail(StrCat("property list: count type '", t[2], "' is not an integer type"));
        }
        if (!ParsePlyType(t[3], &p.type))
          r.Fail(StrCat("property list: unknown type '", t[3], "'"));
        p.name = std::string(t[4]);
      } else {
        if (t.size() < 3) r.Fail("property: expected 'property TYPE NAME'");
        if (!ParsePlyType(t[1], &p.type)) r.Fail(StrCat("property: unknown type '", t[1], "'"));
        p.name = std::string(t[2]);
      }
      elements.back().props.push_back(p);
    } else {
      r.Fail(StrCat("unexpected header line starting with '", t[0], "'"));
    }
  }
  if (!ended) r.Fail("truncated header: no end_header");
  if (format.empty()) r.Fail("header has no 'format' line");
  out.format = "ply-" + format;
  const size_t body = std::min(r.pos(), data.size());
  const int header_lines = r.line();

  RawMesh raw;
  raw.poly_start.push_back(0);
  long long nv_declared = -1;
  // Which vertex properties we keep: index into props, -1 absent.
  for (const PlyElement& e : elements) {
    if (e.name == "vertex") nv_declared = e.count;
  }
  if (nv_declared < 0) r.Fail("no 'element vertex'");

  // Bound counts before reserving: every element instance takes >= 1 byte (binary) / 2 bytes
  // (ascii).
  for (const PlyElement& e : elements) {
    size_t min_bytes = 0;
    for (const auto& p : e.props)
      min_bytes += p.is_list ? PlyTypeSize(p.count_type) : PlyTypeSize(p.type);
    if (format == "ascii") min_bytes = std::max<size_t>(min_bytes, 2) / 2;
    // A binary element without properties occupies no bytes, so its count is unbounded by the
    // file size: only allow it where there is nothing to read per instance (skipped below).
    if (min_bytes > 0 && static_cast<size_t>(e.count) > (data.size() - body) / min_bytes + 1) {
      throw Error(StrCat(label, ":", e.line, ": element ", e.name, " count ", e.count,
                         " exceeds what the file (", data.size(), " bytes) can hold"));
    }
  }

  const bool ascii = format == "ascii";
  LineReader body_lines(data.substr(body), label);
  ByteReader br(data, body, format == "binary_big_endian", label);
  std::vector<double> scalars;
  std::vector<std::vector<double>> lists;
  for (const PlyElement& e : elements) {
    int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, ir = -1, ig = -1, ib = -1,
        iface = -1;
    for (size_t k = 0; k < e.props.size(); ++k) {
      const auto& p = e.props[k];
      const int kk = static_cast<int>(k);
      if (p.is_list) {
        if (p.name == "vertex_indices" || p.name == "vertex_index") iface = kk;
        continue;
      }
      if (p.name == "x")
        ix = kk;
      else if (p.name == "y")
        iy = kk;
      else if (p.name == "z")
        iz = kk;
      else if (p.name == "nx")
        inx = kk;
      else if (p.name == "ny")
        iny = kk;
      else if (p.name == "nz")
        inz = kk;
      else if (p.name == "red" || p.name == "r")
        ir = kk;
      else if (p.name == "green" || p.name == "g")
        ig = kk;
      else if (p.name == "blue" || p.name == "b")
        ib = kk;
    }
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    if (is_vertex && (ix < 0 || iy < 0 || iz < 0)) {
      throw Error(StrCat(label, ":", e.line, ": element vertex: expected properties x, y and z"));
    }
    if (is_face && iface < 0) {
      throw Error(
          StrCat(label, ":", e.line,
                 ": element face: expected a list property vertex_indices or vertex_index"));
    }
    const bool has_n = is_vertex && inx >= 0 && iny >= 0 && inz >= 0;
    const bool has_c = is_vertex && ir >= 0 && ig >= 0 && ib >= 0;
    if (is_vertex) raw.v.reserve(static_cast<size_t>(e.count));
    if (is_face) {
      raw.poly_start.reserve(static_cast<size_t>(e.count) + 1);
      raw.poly_idx.reserve(static_cast<size_t>(e.count) * 3);
    }
    scalars.assign(e.props.size(), 0.0);
    lists.assign(e.props.size(), {});
    // Binary instances of an element without properties are zero bytes long: nothing to read,
    // and looping `count` times (up to 2^63, from a hostile header) would hang.
    if (!ascii && e.props.empty()) continue;
    for (long long i = 0; i < e.count; ++i) {
      const size_t at = br.pos();
      if (ascii) {
        if (!body_lines.Next(&t)) {
          throw Error(StrCat(label, ":", header_lines + body_lines.line(), ": truncated: element ",
                             e.name, " expects ", e.count, " entries, got ", i));
        }
        size_t k = 0;
        const auto fail = [&](const std::string& what) {
          throw Error(StrCat(label, ":", header_lines + body_lines.line(), ": ", e.name, " ", i,
                             ": ", what));
        };
        for (size_t p = 0; p < e.props.size(); ++p) {
          const auto& prop = e.props[p];
          if (k >= t.size()) fail(StrCat("expected a value for property ", prop.name));
          if (prop.is_list) {
            const long long n = body_lines.Int(t[k++], "list count");
            if (n < 0 || static_cast<size_t>(n) > t.size() - k) {
              fail(StrCat("list ", prop.name, ": count ", n, " but ", t.size() - k,
                          " values on the line"));
            }
            lists[p].clear();
            for (long long j = 0; j < n; ++j)
              lists[p].push_back(body_lines.Real(t[k++], prop.name.c_str()));
          } else {
            scalars[p] = body_lines.Real(t[k++], prop.name.c_str());
          }
        }
      } else {
        for (size_t p = 0; p < e.props.size(); ++p) {
          const auto& prop = e.props[p];
          if (prop.is_list) {
            const double n = br.Read(prop.count_type, "list count");
            if (n < 0 || n * PlyTypeSize(prop.type) > static_cast<double>(br.remaining())) {
              br.Fail(at, StrCat(e.name, " ", i, ": truncated: list ", prop.name, " count ", n,
                                 " exceeds the remaining bytes"));
            }
            lists[p].resize(static_cast<size_t>(n));
            for (auto& x : lists[p]) x = br.Read(prop.type, prop.name.c_str());
          } else {
            scalars[p] = br.Read(prop.type, prop.name.c_str());
          }
        }
      }
      if (is_vertex) {
        raw.v.emplace_back(scalars[ix], scalars[iy], scalars[iz]);
        if (has_n) raw.n.emplace_back(scalars[inx], scalars[iny], scalars[inz]);
        if (has_c) {
          Rgb c;
          const int idx[3] = {ir, ig, ib};
          for (int j = 0; j < 3; ++j) {
            double x = scalars[idx[j]];
            if (!IsIntegral(e.props[idx[j]].type)) x *= 255.0;
            c[j] =
                static_cast<uint8_t>(std::clamp(std::lround(std::isfinite(x) ? x : 0.0), 0L, 255L));
          }
          raw.c.push_back(c);
        }
      } else if (is_face) {
        const auto& l = lists[iface];
        const auto where = [&]() {
          return ascii ? StrCat(label, ":", header_lines + body_lines.line(), ": ")
                       : StrCat(label, ": byte ", at, ": ");
        };
        if (l.size() < 3)
          throw Error(
              StrCat(where(), "face ", i, ": expected at least 3 vertices, got ", l.size()));
        for (double x : l) {
          if (!(x >= 0 && x < static_cast<double>(nv_declared)) || x != std::floor(x)) {
            throw Error(StrCat(where(), "face ", i, ": vertex index ", x, " out of range [0, ",
                               nv_declared, ")"));
          }
          raw.poly_idx.push_back(static_cast<int>(x));
        }
        raw.poly_start.push_back(static_cast<int>(raw.poly_idx.size()));
      }
    }
  }
  Finish(raw, &out);
  return out;
}

MeshReadResult ReadPly(const std::string& path) { return ParsePly(ReadFile(path), path); }

namespace {

template <typename T>
void PutBin(std::string* s, T v, bool big) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) std::reverse(b, b + sizeof(T));
  s->append(reinterpret_cast<const char*>(b), sizeof(T));
}

}  // namespace

std::string FormatPly(const Mesh& mesh, const std::vector<Eigen::Vector3f>& normals,
                      PlyFormat format) {
  HRIBENCH_CHECK(normals.empty() || normals.size() == mesh.vertices.size());
  HRIBENCH_CHECK(mesh.vertex_colors.empty() || mesh.vertex_colors.size() == mesh.vertices.size());
  const bool has_n = !normals.empty(), has_c = !mesh.vertex_colors.empty();
  std::string s =
      StrCat("ply\nformat ", PlyFormatName(format), " 1.0\ncomment hribench\nelement vertex ",
             mesh.vertices.size(), "\nproperty float x\nproperty float y\nproperty float z\n");
  if (has_n) s += "property float nx\nproperty float ny\nproperty float nz\n";
  if (has_c) s += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  s += StrCat("element face ", mesh.faces.size(),
              "\nproperty list uchar int vertex_indices\nend_header\n");
  if (format == PlyFormat::kAscii) {
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
      const auto& v = mesh.vertices[i];
      AppendF(&s, "%.9g", v.x());
      AppendF(&s, " %.9g", v.y());
      AppendF(&s, " %.9g", v.z());
      if (has_n) {
        for (int k = 0; k < 3; ++k) AppendF(&s, " %.9g", normals[i][k]);
      }
      if (has_c) {
        const Rgb& c = mesh.vertex_colors[i];
        s += StrCat(" ", int(c[0]), " ", int(c[1]), " ", int(c[2]));
      }
      s += '\n';
    }
    for (const auto& f : mesh.faces) s += StrCat("3 ", f[0], " ", f[1], " ", f[2], "\n");
    return s;
  }
  const bool big = format == PlyFormat::kBinaryBigEndian;
  s.reserve(s.size() + mesh.vertices.size() * 27 + mesh.faces.size() * 13);
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) PutBin<float>(&s, mesh.vertices[i][k], big);
    if (has_n) {
      for (int k = 0; k < 3; ++k) PutBin<float>(&s, normals[i][k], big);
    }
    if (has_c) {
      for (int k = 0; k < 3; ++k) s += static_cast<char>(mesh.vertex_colors[i][k]);
    }
  }
  for (const auto& f : mesh.faces) {
    s += static_cast<char>(3);
    for (int k = 0; k < 3; ++k) PutBin<int32_t>(&s, f[k], big);
  }
  return s;
}

void WritePly(const std::string& path, const Mesh& mesh,
              const std::vector<Eigen::Vector3f>& normals, PlyFormat format) {
  WriteFileAtomic(path, FormatPly(mesh, normals, format));
}

// ------------------------------------------------------------------------------------ dispatch

namespace {
std::string Ext(const std::string& path) {
  return Lower(std::filesystem::path(path).extension().string());
}
}  // namespace

MeshReadResult ReadMesh(const std::string& path) {
  const std::string ext = Ext(path);
  if (ext == ".off") return ReadOff(path);
  if (ext == ".ply") return ReadPly(path);
  if (ext == ".pcd") {  // a point model (issue 12): vertices only, organised NaN pixels dropped
    CloudReadResult c = ReadPcd(path);
    MeshReadResult m;
    m.mesh.name = std::filesystem::path(path).stem().string();
    for (size_t i = 0; i < c.cloud.size(); ++i) {
      if (!c.cloud.points[i].allFinite()) continue;
      m.mesh.vertices.push_back(c.cloud.points[i]);
      if (c.cloud.has_normals()) m.normals.push_back(c.cloud.normals[i]);
      if (c.cloud.has_colors()) m.mesh.vertex_colors.push_back(c.cloud.colors[i]);
    }
    m.dropped_nan = c.dropped_nan;
    m.format = c.format;
    m.viewpoint = c.viewpoint;
    return m;
  }
  throw Error(StrCat(path, ": unknown mesh extension '", ext, "', expected .off, .ply or .pcd"));
}

CloudReadResult ReadCloud(const std::string& path) {
  const std::string ext = Ext(path);
  if (ext == ".pcd") return ReadPcd(path);
  if (ext != ".off" && ext != ".ply") {
    throw Error(StrCat(path, ": unknown cloud extension '", ext, "', expected .pcd, .ply or .off"));
  }
  MeshReadResult m = ReadMesh(path);
  CloudReadResult out;
  out.cloud.points = std::move(m.mesh.vertices);
  out.cloud.normals = std::move(m.normals);
  out.cloud.colors = std::move(m.mesh.vertex_colors);
  out.faces = std::move(m.mesh.faces);
  out.dropped_nan = m.dropped_nan;
  out.format = m.format;
  return out;
}

// ------------------------------------------------------------------------------------------ .xf

double OrthonormalityError(const Eigen::Matrix3d& R) {
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
}

Rigid3d ParseXf(std::string_view data, const std::string& label, double rigid_tolerance) {
  LineReader r(data, label);
  std::vector<std::string_view> t;
  Eigen::Matrix4d M;
  for (int row = 0; row < 4; ++row) {
    if (!r.Next(&t)) r.Fail(StrCat("truncated: expected 4 rows of 4 numbers, got ", row, " rows"));
    if (t.size() != 4) r.Fail(StrCat("row ", row + 1, ": expected 4 numbers, got ", t.size()));
    for (int c = 0; c < 4; ++c) {
      M(row, c) = r.Real(t[c], "matrix entry");
      if (!std::isfinite(M(row, c)))
        r.Fail(StrCat("row ", row + 1, ": non-finite entry '", t[c], "'"));
    }
  }
  if (r.Next(&t)) r.Fail("unexpected content after the 4x4 matrix");
  const Eigen::RowVector4d last = M.row(3);
  if ((last - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-6) {
    throw Error(StrCat(label, ":4: last row: expected 0 0 0 1, got ", last(0), " ", last(1), " ",
                       last(2), " ", last(3)));
  }
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  const double err = OrthonormalityError(R);
  if (err > rigid_tolerance || R.determinant() < 0) {
    throw Error(StrCat(label, ":1: rotation block is not a rotation: max |R^T R - I| = ", err,
                       " (tolerance ", rigid_tolerance, "), det = ", R.determinant()));
  }
  Rigid3d T = Rigid3d::Identity();
  T.linear() = R;
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

Rigid3d ReadXf(const std::string& path, double rigid_tolerance) {
  return ParseXf(ReadFile(path), path, rigid_tolerance);
}

std::string FormatXf(const Rigid3d& T) {
  const Eigen::Matrix4d M = T.matrix();
  std::string s;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      const double v = (r == 3) ? (c == 3 ? 1.0 : 0.0) : M(r, c);
      AppendF(&s, c ? " %.17g" : "%.17g", v == 0.0 ? 0.0 : v);  // no "-0"
    }
    s += '\n';
  }
  return s;
}

void WriteXf(const std::string& path, const Rigid3d& T) { WriteFileAtomic(path, FormatXf(T)); }

}  // namespace hribench::cloud
