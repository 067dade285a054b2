#include "core/image/imageclef.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/cloud/io.h"
#include "core/image/strict_decode.h"
#include "core/util/error.h"
#include "core/util/fs.h"

namespace hribench::imageclef {
namespace {

std::string Trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

std::string JoinNames(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

// Calls fn(line_number, line) for each line (without the newline).
template <typename Fn>
void ForEachLine(std::string_view text, Fn fn) {
  size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(pos, end - pos);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    fn(++line, l);
    pos = end + 1;
  }
}

std::string JoinPath(const std::string& root, const std::string& rel) {
  if (root.empty() || (!rel.empty() && rel[0] == '/')) return rel;
  return root.back() == '/' ? root + rel : root + "/" + rel;
}

cv::Mat ToMat(const ImageU8& img) {
  HRIBENCH_CHECK(img.channels == 1 || img.channels == 3);
  cv::Mat m(img.height, img.width, img.channels == 3 ? CV_8UC3 : CV_8UC1,
            const_cast<uint8_t*>(img.data.data()));
  if (img.channels == 1) return m.clone();
  cv::Mat bgr;
  cv::cvtColor(m, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

std::string Encode(const cv::Mat& m, const std::string& ext, const std::vector<int>& params) {
  std::vector<uchar> buf;
  if (!cv::imencode(ext, m, buf, params)) throw Error(StrCat("OpenCV could not encode a ", ext, " image"));
  return std::string(buf.begin(), buf.end());
}

cv::Mat Decode(const std::string& path, int flags) {
  if (!FileExists(path)) throw Error(StrCat(path, ": file does not exist"));
  const std::string bytes = ReadFile(path);
  image::ValidateEncodedImage(bytes, path);  // OpenCV decodes truncated JPEGs silently
  std::vector<uchar> buf(bytes.begin(), bytes.end());
  cv::Mat m = cv::imdecode(buf, flags);
  if (m.empty()) throw Error(StrCat(path, ": not a readable image (JPEG/PNG expected)"));
  return m;
}

}  // namespace

const char* EditionName(Edition e) { return e == Edition::k2012 ? "2012" : "2013"; }

Edition EditionFromName(const std::string& name) {
  if (name == "2012") return Edition::k2012;
  if (name == "2013") return Edition::k2013;
  throw Error(StrCat("unknown ImageCLEF edition '", name, "': expected one of 2012, 2013"));
}

// The real RobotVision@ImageCLEF 2012 ground truth and run files spell the video-conference room
// "VisioConference" (as 2013 does); the thesis's Table 2.1 prints "Video Conference". The real
// spelling is the category name (and what generated data write); "VideoConference" is accepted
// as an alias in 2012 (older generated data, the thesis's spelling).
const std::vector<std::string>& Categories(Edition e) {
  static const std::vector<std::string> k2012 = {
      "Corridor",        "ElevatorArea",    "PrinterRoom",   "LoungeArea", "ProfessorOffice",
      "StudentOffice",   "VisioConference", "TechnicalRoom", "Toilet"};
  static const std::vector<std::string> k2013 = {
      "Corridor",  "Hall",      "ProfessorOffice", "StudentOffice",   "TechnicalRoom",
      "Toilet",    "Secretary", "VisioConference", "Warehouse",       "ElevatorArea"};
  return e == Edition::k2012 ? k2012 : k2013;
}

int CategoryIndex(Edition e, const std::string& name) {
  const auto& c = Categories(e);
  const std::string& n =
      (e == Edition::k2012 && name == "VideoConference") ? c[6] : name;  // alias, see above
  const auto it = std::find(c.begin(), c.end(), n);
  return it == c.end() ? -1 : static_cast<int>(it - c.begin());
}

std::string LayoutPatterns::Check() const {
  if (visual.empty()) return "layout: the visual image pattern must not be empty";
  if (labels.empty()) return "layout: the ground-truth list pattern must not be empty";
  for (const std::string* p : {&visual, &depth, &raw_depth, &cloud}) {
    if (!p->empty() && p->find("{n}") == std::string::npos)
      return StrCat("layout: pattern '", *p, "' must contain {n} (the frame number)");
  }
  if (digits < 1 || digits > 9) return "layout: digits must lie in [1, 9]";
  return "";
}

LayoutPatterns DefaultPatterns(Edition e) {
  LayoutPatterns p;
  if (e == Edition::k2013) {
    p.visual = "{seq}/rgb/rgb_{n}.jpg";
    p.depth = "";
    p.raw_depth = "";
    p.cloud = "{seq}/pcd/cloud_{n}.pcd";
  }
  return p;
}

std::string ExpandPattern(const std::string& pattern, const std::string& seq, int n, int digits) {
  char num[32];
  std::snprintf(num, sizeof num, "%0*d", digits, n);
  std::string out;
  for (size_t i = 0; i < pattern.size();) {
    if (pattern.compare(i, 5, "{seq}") == 0) {
      out += seq;
      i += 5;
    } else if (pattern.compare(i, 3, "{n}") == 0) {
      out += num;
      i += 3;
    } else {
      out += pattern[i++];
    }
  }
  return out;
}

std::vector<GroundTruthLine> ParseGroundTruth(std::string_view text, const std::string& source,
                                              Edition e) {
  std::vector<GroundTruthLine> out;
  std::map<int, int> seen;  // frame number -> line
  ForEachLine(text, [&](int line, std::string_view l) {
    const std::string t = Trim(l);
    if (t.empty() || t[0] == '#') return;
    const size_t colon = t.find(':');
    if (colon == std::string::npos) {
      throw Error(StrCat(source, ":", line, ": malformed ground-truth line '", t,
                         "': expected 'rgb_<n>.jpg: <Room>'"));
    }
    GroundTruthLine g;
    g.line = line;
    g.image = Trim(std::string_view(t).substr(0, colon));
    g.label = Trim(std::string_view(t).substr(colon + 1));
    if (g.image.empty() || g.label.empty() || g.label.find(' ') != std::string::npos) {
      throw Error(StrCat(source, ":", line, ": malformed ground-truth line '", t,
                         "': expected 'rgb_<n>.jpg: <Room>'"));
    }
    g.category = CategoryIndex(e, g.label);
    if (g.category < 0) {
      throw Error(StrCat(source, ":", line, ": unknown room '", g.label, "': expected one of ",
                         JoinNames(Categories(e))));
    }
    // Frame number: the last run of digits in the image name.
    size_t end = g.image.find_last_of("0123456789");
    if (end == std::string::npos) {
      throw Error(StrCat(source, ":", line, ": image name '", g.image, "' has no frame number"));
    }
    size_t begin = end;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(g.image[begin - 1]))) --begin;
    if (end - begin + 1 > 9) {
      throw Error(StrCat(source, ":", line, ": frame number in '", g.image, "' is too long"));
    }
    g.number = std::stoi(g.image.substr(begin, end - begin + 1));
    const auto [it, inserted] = seen.emplace(g.number, line);
    if (!inserted) {
      throw Error(StrCat(source, ":", line, ": frame ", g.number, " already listed on line ",
                         it->second));
    }
    out.push_back(g);
  });
  return out;
}

std::string FormatGroundTruth(const std::vector<std::pair<std::string, std::string>>& image_label) {
  std::string s;
  for (const auto& [img, label] : image_label) s += img + ": " + label + "\n";
  return s;
}

Sequence LoadSequence(const std::string& root, const std::string& seq, Edition e,
                      const LayoutPatterns& p, bool check_files) {
  const std::string err = p.Check();
  if (!err.empty()) throw Error(err);
  Sequence s;
  s.name = seq;
  s.list_path = JoinPath(root, ExpandPattern(p.labels, seq, 0, p.digits));
  if (!FileExists(s.list_path)) {
    throw Error(StrCat(s.list_path, ": ground-truth list of sequence '", seq, "' does not exist"));
  }
  const std::vector<GroundTruthLine> lines = ParseGroundTruth(ReadFile(s.list_path), s.list_path, e);
  for (const GroundTruthLine& g : lines) {
    Frame f;
    f.number = g.number;
    f.label = g.label;
    f.category = g.category;
    f.visual_path = JoinPath(root, ExpandPattern(p.visual, seq, g.number, p.digits));
    if (!p.depth.empty()) f.depth_path = JoinPath(root, ExpandPattern(p.depth, seq, g.number, p.digits));
    if (!p.raw_depth.empty())
      f.raw_depth_path = JoinPath(root, ExpandPattern(p.raw_depth, seq, g.number, p.digits));
    if (!p.cloud.empty()) f.cloud_path = JoinPath(root, ExpandPattern(p.cloud, seq, g.number, p.digits));
    if (check_files) {
      const std::pair<const char*, const std::string*> files[] = {
          {"visual image", &f.visual_path}, {"depth image", &f.depth_path},
          {"raw depth image", &f.raw_depth_path}, {"point cloud", &f.cloud_path}};
      for (const auto& [what, path] : files) {
        if (!path->empty() && !FileExists(*path)) {
          throw Error(StrCat(s.list_path, ":", g.line, ": missing ", what, " ", *path, " of frame ",
                             g.number));
        }
      }
    }
    s.frames.push_back(std::move(f));
  }
  return s;
}

ImageU8 ReadRgb(const std::string& path) {
  cv::Mat m = Decode(path, cv::IMREAD_COLOR);
  cv::Mat rgb;
  cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
  ImageU8 out(rgb.cols, rgb.rows, 3);
  for (int y = 0; y < rgb.rows; ++y)
    std::copy(rgb.ptr<uint8_t>(y), rgb.ptr<uint8_t>(y) + 3 * rgb.cols, &out.at(0, y, 0));
  return out;
}

ImageU16 ReadDepth16(const std::string& path) {
  cv::Mat m = Decode(path, cv::IMREAD_ANYDEPTH);
  if (m.type() != CV_16UC1) {
    throw Error(StrCat(path, ": expected a 16-bit single-channel depth PNG"));
  }
  ImageU16 out(m.cols, m.rows, 1);
  for (int y = 0; y < m.rows; ++y)
    std::copy(m.ptr<uint16_t>(y), m.ptr<uint16_t>(y) + m.cols, &out.at(0, y, 0));
  return out;
}

std::string EncodeJpeg(const ImageU8& rgb, int quality) {
  return Encode(ToMat(rgb), ".jpg", {cv::IMWRITE_JPEG_QUALITY, quality});
}
std::string EncodePng(const ImageU8& img) {
  return Encode(ToMat(img), ".png", {cv::IMWRITE_PNG_COMPRESSION, 3});
}
std::string EncodePng16(const ImageU16& depth) {
  HRIBENCH_CHECK(depth.channels == 1);
  cv::Mat m(depth.height, depth.width, CV_16UC1, const_cast<uint16_t*>(depth.data.data()));
  return Encode(m, ".png", {cv::IMWRITE_PNG_COMPRESSION, 3});
}
void WriteJpeg(const std::string& path, const ImageU8& rgb, int quality) {
  WriteFileAtomic(path, EncodeJpeg(rgb, quality));
}
void WritePng(const std::string& path, const ImageU8& img) { WriteFileAtomic(path, EncodePng(img)); }
void WritePng16(const std::string& path, const ImageU16& depth) {
  WriteFileAtomic(path, EncodePng16(depth));
}

PointCloud ReadCloud2013(const std::string& path, int width, int height) {
  if (!FileExists(path)) throw Error(StrCat(path, ": point cloud file does not exist"));
  cloud::CloudReadResult r = cloud::ReadPcd(path);
  if (!r.cloud.organised() || r.cloud.width != width || r.cloud.height != height) {
    throw Error(StrCat(path, ": expected an organised ", width, "x", height, " cloud, got ",
                       r.cloud.organised() ? StrCat(r.cloud.width, "x", r.cloud.height)
                                           : StrCat("an unorganised one of ", r.cloud.size(), " points")));
  }
  if (!r.cloud.has_colors()) throw Error(StrCat(path, ": expected XYZRGB points (no rgb field)"));
  return std::move(r.cloud);
}

void WriteCloud2013(const std::string& path, const PointCloud& cloud, bool compressed) {
  HRIBENCH_CHECK(cloud.organised() && cloud.has_colors());
  cloud::WritePcd(path, cloud,
                  compressed ? cloud::PcdFormat::kBinaryCompressed : cloud::PcdFormat::kBinary);
}

std::string FormatRunFile(const std::vector<RunEntry>& entries) {
  std::string s;
  char num[32];
  for (const RunEntry& r : entries) {
    std::snprintf(num, sizeof num, "%05d", r.frame);
    s += num;
    if (!r.label.empty()) s += " " + r.label;
    s += "\n";
  }
  return s;
}

void WriteRunFile(const std::string& path, const std::vector<RunEntry>& entries) {
  WriteFileAtomic(path, FormatRunFile(entries));
}

std::vector<RunEntry> ParseRunFile(std::string_view text, const std::string& source, Edition e) {
  std::vector<RunEntry> out;
  std::map<int, int> seen;
  ForEachLine(text, [&](int line, std::string_view l) {
    const std::string t = Trim(l);
    if (t.empty()) return;
    size_t k = 0;
    while (k < t.size() && std::isdigit(static_cast<unsigned char>(t[k]))) ++k;
    if (k == 0 || k > 9 || (k < t.size() && !std::isspace(static_cast<unsigned char>(t[k])))) {
      throw Error(StrCat(source, ":", line, ": malformed run line '", t,
                         "': expected '<frame number> [<Room>]', e.g. '00001 Corridor'"));
    }
    RunEntry r;
    r.frame = std::stoi(t.substr(0, k));
    r.label = Trim(std::string_view(t).substr(k));
    if (!r.label.empty() && CategoryIndex(e, r.label) < 0) {
      throw Error(StrCat(source, ":", line, ": unknown room '", r.label, "': expected one of ",
                         JoinNames(Categories(e)), " or nothing (not classified)"));
    }
    const auto [it, inserted] = seen.emplace(r.frame, line);
    if (!inserted) {
      throw Error(StrCat(source, ":", line, ": frame ", r.frame, " already listed on line ", it->second));
    }
    out.push_back(r);
  });
  return out;
}

std::vector<RunEntry> ReadRunFile(const std::string& path, Edition e) {
  if (!FileExists(path)) throw Error(StrCat(path, ": run file does not exist"));
  return ParseRunFile(ReadFile(path), path, e);
}

void WriteContactSheet(const std::string& path, const std::string& title,
                       const std::vector<SheetRow>& rows, int thumb_width) {
  const int tw = thumb_width, th = thumb_width * 3 / 4, label_w = 170, head = 28;
  cv::Mat sheet(head + static_cast<int>(rows.size()) * (th + 4), label_w + 2 * (tw + 4), CV_8UC3,
                cv::Scalar(255, 255, 255));
  cv::putText(sheet, title, cv::Point(6, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  for (size_t i = 0; i < rows.size(); ++i) {
    const int y = head + static_cast<int>(i) * (th + 4);
    cv::putText(sheet, rows[i].label, cv::Point(6, y + th / 2 + 5), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    const ImageU8* imgs[2] = {&rows[i].rgb, &rows[i].depth_colour};
    for (int k = 0; k < 2; ++k) {
      if (imgs[k]->empty()) continue;
      cv::Mat small;
      cv::resize(ToMat(*imgs[k]), small, cv::Size(tw, th), 0, 0, cv::INTER_AREA);
      small.copyTo(sheet(cv::Rect(label_w + k * (tw + 4), y, tw, th)));
    }
  }
  WriteFileAtomic(path, Encode(sheet, ".png", {cv::IMWRITE_PNG_COMPRESSION, 6}));
}

}  // namespace hribench::imageclef
