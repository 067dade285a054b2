// The only translation unit of core/cloud that includes PCL (ARCHITECTURE: PCL at the edges).
// The PCD header is validated here first (with line numbers and byte offsets), so that PCL only
// ever sees self-consistent files and our messages name the file and where it went wrong.
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include "core/cloud/io.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/read_observer.h"

namespace hribench::cloud {

namespace {

struct PcdHeader {
  std::vector<std::string> fields;
  std::vector<int> sizes, counts;
  std::vector<char> types;
  long long width = -1, height = -1, points = -1;
  std::string data;
  size_t data_offset = 0;
  bool viewpoint = false;  // a VIEWPOINT line was present
};

void SplitWs(std::string_view line, std::vector<std::string>* out) {
  out->clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) out->emplace_back(line.substr(i, j - i));
    i = j;
  }
}

long long ToInt(const std::string& s, const std::string& path, int line, const char* what) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end == s.c_str() || *end != '\0' || errno != 0) {
    throw Error(StrCat(path, ":", line, ": ", what, ": expected an integer, got '", s, "'"));
  }
  return v;
}

PcdHeader ValidateHeader(const std::string& bytes, const std::string& path) {
  PcdHeader h;
  size_t pos = 0;
  int line_no = 0;
  std::vector<std::string> t;
  while (pos < bytes.size()) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    std::string_view line(bytes.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    SplitWs(line, &t);
    if (t.empty() || t[0][0] == '#') continue;
    const std::string& key = t[0];
    if (key == "VERSION") continue;
    if (key == "VIEWPOINT") {
      h.viewpoint = true;
      continue;
    }
    if (key == "FIELDS" || key == "COLUMNS") {
      h.fields.assign(t.begin() + 1, t.end());
    } else if (key == "SIZE") {
      h.sizes.clear();
      for (size_t i = 1; i < t.size(); ++i) {
        const long long s = ToInt(t[i], path, line_no, "SIZE");
        if (s != 1 && s != 2 && s != 4 && s != 8) {
          throw Error(StrCat(path, ":", line_no, ": SIZE: expected 1, 2, 4 or 8, got ", s));
        }
        h.sizes.push_back(static_cast<int>(s));
      }
    } else if (key == "TYPE") {
      h.types.clear();
      for (size_t i = 1; i < t.size(); ++i) {
        if (t[i] != "F" && t[i] != "I" && t[i] != "U") {
          throw Error(StrCat(path, ":", line_no, ": TYPE: expected F, I or U, got '", t[i], "'"));
        }
        h.types.push_back(t[i][0]);
      }
    } else if (key == "COUNT") {
      h.counts.clear();
      for (size_t i = 1; i < t.size(); ++i) {
        const long long c = ToInt(t[i], path, line_no, "COUNT");
        if (c < 1 || c > 100000) {
          throw Error(StrCat(path, ":", line_no, ": COUNT: expected 1..100000, got ", c));
        }
        h.counts.push_back(static_cast<int>(c));
      }
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (t.size() != 2)
        throw Error(StrCat(path, ":", line_no, ": ", key, ": expected one integer"));
      const long long v = ToInt(t[1], path, line_no, key.c_str());
      if (v < 0) throw Error(StrCat(path, ":", line_no, ": ", key, ": expected >= 0, got ", v));
      (key == "WIDTH" ? h.width : key == "HEIGHT" ? h.height : h.points) = v;
    } else if (key == "DATA") {
      if (t.size() != 2 || (t[1] != "ascii" && t[1] != "binary" && t[1] != "binary_compressed")) {
        throw Error(
            StrCat(path, ":", line_no, ": DATA: expected ascii, binary or binary_compressed"));
      }
      h.data = t[1];
      h.data_offset = std::min(pos, bytes.size());
      break;
    } else {
      throw Error(StrCat(path, ":", line_no, ": unknown PCD header keyword '", key, "'"));
    }
  }
  if (h.data.empty()) throw Error(StrCat(path, ":", line_no, ": truncated header: no DATA line"));
  const size_t nf = h.fields.size();
  if (nf == 0) throw Error(StrCat(path, ": header has no FIELDS"));
  if (h.sizes.size() != nf || h.types.size() != nf) {
    throw Error(StrCat(path, ": header: FIELDS has ", nf, " entries but SIZE has ", h.sizes.size(),
                       " and TYPE ", h.types.size()));
  }
  if (h.counts.empty()) h.counts.assign(nf, 1);
  if (h.counts.size() != nf) {
    throw Error(
        StrCat(path, ": header: FIELDS has ", nf, " entries but COUNT has ", h.counts.size()));
  }
  for (size_t i = 0; i < nf; ++i) {
    if (h.types[i] == 'F' && h.sizes[i] != 4 && h.sizes[i] != 8) {
      throw Error(StrCat(path, ": header: field ", h.fields[i], " TYPE F needs SIZE 4 or 8"));
    }
  }
  if (h.width < 0) throw Error(StrCat(path, ": header has no WIDTH"));
  if (h.height < 0) h.height = 1;
  if (h.points < 0) h.points = h.width * h.height;
  if (h.width * h.height != h.points) {
    throw Error(StrCat(path, ": header: WIDTH * HEIGHT = ", h.width * h.height,
                       " but POINTS = ", h.points));
  }
  size_t point_size = 0;
  for (size_t i = 0; i < nf; ++i) point_size += static_cast<size_t>(h.sizes[i]) * h.counts[i];
  const size_t avail = bytes.size() - h.data_offset;
  if (h.data == "binary" &&
      static_cast<double>(h.points) * point_size > static_cast<double>(avail)) {
    throw Error(StrCat(path, ": byte ", h.data_offset, ": truncated binary data: ", h.points,
                       " points of ", point_size, " bytes need ", h.points * point_size,
                       " bytes, file has ", avail));
  }
  if (h.data == "binary_compressed") {
    if (avail < 8)
      throw Error(StrCat(path, ": byte ", h.data_offset, ": truncated compressed data"));
    uint32_t csize = 0, usize = 0;
    std::memcpy(&csize, bytes.data() + h.data_offset, 4);
    std::memcpy(&usize, bytes.data() + h.data_offset + 4, 4);
    if (csize > avail - 8) {
      throw Error(StrCat(path, ": byte ", h.data_offset, ": compressed size ", csize,
                         " exceeds the remaining ", avail - 8, " bytes"));
    }
    if (static_cast<double>(usize) != static_cast<double>(h.points) * point_size) {
      throw Error(StrCat(path, ": byte ", h.data_offset + 4, ": uncompressed size ", usize,
                         " != POINTS * point size = ", h.points * point_size));
    }
  }
  if (h.data == "ascii" && static_cast<size_t>(h.points) > avail / 2 + 1) {
    throw Error(StrCat(path, ": byte ", h.data_offset, ": ", h.points,
                       " points cannot fit in the remaining ", avail, " bytes"));
  }
  return h;
}

int FieldIndex(const PcdHeader& h, const char* name) {
  for (size_t i = 0; i < h.fields.size(); ++i) {
    if (h.fields[i] == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

const char* PcdFormatName(PcdFormat f) {
  switch (f) {
    case PcdFormat::kAscii:
      return "ascii";
    case PcdFormat::kBinary:
      return "binary";
    case PcdFormat::kBinaryCompressed:
      return "binary_compressed";
  }
  return "?";
}

PcdFormat ParsePcdFormat(const std::string& name) {
  for (PcdFormat f : {PcdFormat::kAscii, PcdFormat::kBinary, PcdFormat::kBinaryCompressed}) {
    if (name == PcdFormatName(f)) return f;
  }
  throw Error(
      StrCat("PCD format: expected one of ascii, binary, binary_compressed, got '", name, "'"));
}

CloudReadResult ReadPcd(const std::string& path) {
  const std::string bytes = ReadFile(path);
  const PcdHeader h = ValidateHeader(bytes, path);
  for (const char* f : {"x", "y", "z"}) {
    const int i = FieldIndex(h, f);
    if (i < 0) throw Error(StrCat(path, ": header: expected fields x, y and z, '", f, "' missing"));
    if (h.types[i] != 'F') throw Error(StrCat(path, ": header: field ", f, " must be TYPE F"));
  }
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  int rc = -1;
  try {
    rc = reader.read(path, blob, origin, orientation, version);
  } catch (const std::exception& e) {  // pcl::PCLException, std::bad_alloc
    throw Error(StrCat(path, ": PCL failed to read the PCD data: ", e.what()));
  }
  if (rc < 0) {
    throw Error(StrCat(path, ": PCL could not parse the PCD data (DATA ", h.data, ", byte ",
                       h.data_offset, " onwards)"));
  }
  // PCL's own header parse can disagree with ours (a fuzzed header with a NUL in SIZE): check the
  // blob it built before copying points out of it.
  for (const auto& f : blob.fields) {
    const size_t bytes_per =
        f.datatype == pcl::PCLPointField::FLOAT64                                               ? 8
        : (f.datatype == pcl::PCLPointField::INT8 || f.datatype == pcl::PCLPointField::UINT8)   ? 1
        : (f.datatype == pcl::PCLPointField::INT16 || f.datatype == pcl::PCLPointField::UINT16) ? 2
                                                                                                : 4;
    if (static_cast<size_t>(f.offset) + bytes_per * std::max<uint32_t>(f.count, 1) >
        blob.point_step)
      throw Error(StrCat(path, ": header: field ", f.name, " does not fit in a point of ",
                         blob.point_step, " bytes"));
  }
  if (static_cast<size_t>(blob.width) * blob.height * blob.point_step > blob.data.size())
    throw Error(StrCat(path, ": PCD data: ", blob.data.size(), " bytes for ",
                       static_cast<size_t>(blob.width) * blob.height, " points of ",
                       blob.point_step, " bytes"));
  CloudReadResult out;
  out.format = "pcd-" + h.data;
  // VIEWPOINT tx ty tz qw qx qy qz: the sensor's pose in the cloud's frame (PCL's sensor_origin_).
  // PCL writes the identity by default, which carries no information: only a non-zero position
  // counts as a viewpoint (the loader then orients normals towards it, issue 12).
  if (h.viewpoint && origin.head<3>().allFinite() && origin.head<3>().squaredNorm() > 0)
    out.viewpoint = Eigen::Vector3f(origin.head<3>());
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2(blob, xyz);
  const bool has_n = FieldIndex(h, "normal_x") >= 0 && FieldIndex(h, "normal_y") >= 0 &&
                     FieldIndex(h, "normal_z") >= 0;
  const bool has_c = FieldIndex(h, "rgb") >= 0 || FieldIndex(h, "rgba") >= 0;
  pcl::PointCloud<pcl::Normal> nrm;
  pcl::PointCloud<pcl::PointXYZRGB> rgb;
  if (has_n) pcl::fromPCLPointCloud2(blob, nrm);
  if (has_c) pcl::fromPCLPointCloud2(blob, rgb);
  const bool organised = blob.height > 1;
  PointCloud& c = out.cloud;
  if (organised) {
    c.width = static_cast<int>(blob.width);
    c.height = static_cast<int>(blob.height);
  }
  for (size_t i = 0; i < xyz.size(); ++i) {
    const Eigen::Vector3f p = xyz[i].getVector3fMap();
    if (!p.allFinite()) {
      ++out.dropped_nan;
      if (!organised) continue;
      c.points.push_back(Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
    } else {
      c.points.push_back(p);
    }
    if (has_n) c.normals.push_back(nrm[i].getNormalVector3fMap());
    if (has_c) c.colors.push_back(Rgb(rgb[i].r, rgb[i].g, rgb[i].b));
  }
  return out;
}

namespace {

template <typename PointT>
void SaveWith(const std::string& path, const PointCloud& in, PcdFormat format,
              void (*fill)(const PointCloud&, size_t, PointT*)) {
  pcl::PointCloud<PointT> pc;
  pc.resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) fill(in, i, &pc[i]);
  if (in.organised()) {
    pc.width = static_cast<uint32_t>(in.width);
    pc.height = static_cast<uint32_t>(in.height);
    pc.is_dense = false;
  } else {
    pc.width = static_cast<uint32_t>(in.size());
    pc.height = 1;
    pc.is_dense = true;
  }
  const std::filesystem::path p(path);
  if (p.has_parent_path()) MakeDirs(p.parent_path().string());
  const std::string tmp = path + ".tmp-pcd";
  pcl::PCDWriter writer;
  int rc = 0;
  switch (format) {
    case PcdFormat::kAscii:
      rc = writer.writeASCII(tmp, pc, 9);
      break;
    case PcdFormat::kBinary:
      rc = writer.writeBinary(tmp, pc);
      break;
    case PcdFormat::kBinaryCompressed:
      rc = writer.writeBinaryCompressed(tmp, pc);
      break;
  }
  if (rc < 0) throw Error(StrCat(path, ": PCL could not write the PCD file"));
  // Re-write through WriteFileAtomic for fsync + atomic rename semantics.
  std::string bytes;
  {
    ScopedReadObserver none(nullptr);  // our own temp file, not an input of whoever writes
    bytes = ReadFile(tmp);
  }
  std::filesystem::remove(tmp);
  WriteFileAtomic(path, bytes);
}

}  // namespace

void WritePcd(const std::string& path, const PointCloud& cloud, PcdFormat format) {
  HRIBENCH_CHECK(cloud.normals.empty() || cloud.normals.size() == cloud.size());
  HRIBENCH_CHECK(cloud.colors.empty() || cloud.colors.size() == cloud.size());
  const bool n = cloud.has_normals(), c = cloud.has_colors();
  if (n && c) {
    SaveWith<pcl::PointXYZRGBNormal>(path, cloud, format,
                                     [](const PointCloud& in, size_t i, pcl::PointXYZRGBNormal* p) {
                                       p->getVector3fMap() = in.points[i];
                                       p->getNormalVector3fMap() = in.normals[i];
                                       p->r = in.colors[i][0];
                                       p->g = in.colors[i][1];
                                       p->b = in.colors[i][2];
                                       p->a = 255;
                                       p->curvature = 0.f;
                                     });
  } else if (n) {
    SaveWith<pcl::PointNormal>(path, cloud, format,
                               [](const PointCloud& in, size_t i, pcl::PointNormal* p) {
                                 p->getVector3fMap() = in.points[i];
                                 p->getNormalVector3fMap() = in.normals[i];
                                 p->curvature = 0.f;
                               });
  } else if (c) {
    SaveWith<pcl::PointXYZRGB>(path, cloud, format,
                               [](const PointCloud& in, size_t i, pcl::PointXYZRGB* p) {
                                 p->getVector3fMap() = in.points[i];
                                 p->r = in.colors[i][0];
                                 p->g = in.colors[i][1];
                                 p->b = in.colors[i][2];
                                 p->a = 255;
                               });
  } else {
    SaveWith<pcl::PointXYZ>(path, cloud, format,
                            [](const PointCloud& in, size_t i, pcl::PointXYZ* p) {
                              p->getVector3fMap() = in.points[i];
                            });
  }
}

}  // namespace hribench::cloud
