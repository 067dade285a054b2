#include "core/cloud/benchmark.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/cloud/io.h"
#include "core/cloud/kdtree.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/parallel.h"

namespace hribench::cloud {

namespace fs = std::filesystem;

const char* SceneConfigFormatName(SceneConfigFormat f) {
  switch (f) {
    case SceneConfigFormat::kTombariIni:
      return "tombari_ini";
    case SceneConfigFormat::kHribench:
      return "hribench";
  }
  return "?";
}

std::vector<std::string> SceneConfigFormatNames() { return {"tombari_ini", "hribench"}; }

SceneConfigFormat ParseSceneConfigFormat(const std::string& name) {
  if (name == "tombari_ini") return SceneConfigFormat::kTombariIni;
  if (name == "hribench") return SceneConfigFormat::kHribench;
  throw Error(StrCat("unknown scene config format '", name, "', expected tombari_ini or hribench"));
}

const char* NormalOrientationName(NormalOrientation o) {
  switch (o) {
    case NormalOrientation::kFaces:
      return "faces";
    case NormalOrientation::kFileNormals:
      return "file_normals";
    case NormalOrientation::kPcdViewpoint:
      return "pcd_viewpoint";
    case NormalOrientation::kStanfordScan:
      return "stanford_scan";
    case NormalOrientation::kLayoutViewpoint:
      return "layout_viewpoint";
    case NormalOrientation::kOrigin:
      return "origin";
  }
  return "?";
}

std::string BenchmarkPatterns::Check() const {
  const std::string& P = field_prefix;
  auto has = [](const std::string& pattern, const char* name) {
    return pattern.find(StrCat("{", name, "}")) != std::string::npos;
  };
  // Placeholders must be well formed and only those available where the pattern is used.
  auto allowed = [&](const std::string& pattern, const char* field,
                     std::vector<std::string> names) -> std::string {
    try {
      for (const std::string& n : PatternPlaceholders(pattern, P + field)) {
        if (std::find(names.begin(), names.end(), n) == names.end()) {
          std::string list;
          for (const auto& a : names) list += (list.empty() ? "{" : ", {") + a + "}";
          return StrCat(P, field, ": placeholder {", n,
                        "} is not available here (available: ", list, ")");
        }
      }
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  std::string e;
  if (!scene_configs.empty()) {
    if (!models.empty() || !scenes.empty() || !ground_truth.empty()) {
      return StrCat(P, "scene_configs: set either scene_configs (the configs list each scene's ",
                    "models and ground truths) or models + scenes + ground_truth, not both");
    }
    if (!(e = allowed(scene_configs, "scene_configs", {"scene", "noise"})).empty()) return e;
    if (config_scene_file.empty())
      return StrCat(P, "config_scene_file: expected a pattern such as {dir}/{stem}{ext}");
    if (config_model_file.empty())
      return StrCat(P, "config_model_file: expected a pattern such as {dir}/{stem}{ext}");
    if (!(e = allowed(config_scene_file, "config_scene_file", {"dir", "stem", "ext", "noise"}))
             .empty())
      return e;
    if (!(e = allowed(config_model_file, "config_model_file", {"dir", "stem", "ext"})).empty())
      return e;
    if (has(scene_configs, "noise") && has(config_scene_file, "noise")) {
      return StrCat(P, "config_scene_file: {noise} is already taken from scene_configs");
    }
    if (scene_config_format == SceneConfigFormat::kHribench &&
        (has(scene_configs, "noise") || has(config_scene_file, "noise"))) {
      return StrCat(P,
                    "scene_config_format: hribench configs carry their noise_mr; remove {noise} ",
                    "from scene_configs and config_scene_file");
    }
  } else {
    if (models.empty() || scenes.empty() || ground_truth.empty()) {
      return StrCat(P,
                    models.empty()   ? "models"
                    : scenes.empty() ? "scenes"
                                     : "ground_truth",
                    ": expected a path pattern (or set scene_configs instead of models, scenes ",
                    "and ground_truth)");
    }
    if (!(e = allowed(models, "models", {"model"})).empty()) return e;
    if (!has(models, "model")) return StrCat(P, "models: expected a {model} placeholder");
    if (!(e = allowed(scenes, "scenes", {"scene", "noise"})).empty()) return e;
    if (!has(scenes, "scene")) return StrCat(P, "scenes: expected a {scene} placeholder");
    std::vector<std::string> gt = {"scene", "model"};
    if (has(scenes, "noise")) gt.push_back("noise");
    if (!(e = allowed(ground_truth, "ground_truth", gt)).empty()) return e;
    if (!has(ground_truth, "scene") || !has(ground_truth, "model"))
      return StrCat(P, "ground_truth: expected {scene} and {model} placeholders");
  }
  for (const std::string& n : noise_levels) {
    char* end = nullptr;
    const double v = std::strtod(n.c_str(), &end);
    if (n.empty() || *end != '\0' || !(v >= 0) || !std::isfinite(v))
      return StrCat(P, "noise_levels: expected decimal numbers as in the file names, got '", n,
                    "'");
  }
  if (!(noise_mr >= 0) || !std::isfinite(noise_mr))
    return StrCat(P, "noise_mr: expected a finite number >= 0, got ", noise_mr);
  return CheckViewpoint();
}

std::string BenchmarkPatterns::CheckViewpoint() const {
  if (viewpoint.empty()) return "";
  if (viewpoint.size() != 3)
    return StrCat(field_prefix, "viewpoint: expected [x, y, z] (3 numbers) or [], got ",
                  viewpoint.size(), " numbers");
  for (double v : viewpoint)
    if (!std::isfinite(v))
      return StrCat(field_prefix, "viewpoint: expected finite numbers, got ", v);
  return "";
}

std::string BenchmarkLayout::Check() const {
  if (root.empty()) return "root: expected the dataset folder, got an empty path";
  if (use_stanford) {
    const std::string& P = patterns.field_prefix;
    if (stanford.conf.empty())
      return StrCat(P, "conf: expected the .conf file of the range scans (relative to the root)");
    if (stanford.partners < 1)
      return StrCat(P, "partners: expected an integer >= 1, got ", stanford.partners);
    if (!(stanford.min_pair_overlap >= 0 && stanford.min_pair_overlap <= 1))
      return StrCat(P, "min_pair_overlap: expected a fraction in [0, 1], got ",
                    stanford.min_pair_overlap);
    const std::string e = patterns.CheckViewpoint();
    if (!e.empty()) return e;
  } else if (use_patterns) {
    const std::string e = patterns.Check();
    if (!e.empty()) return e;
  } else if (const std::string e = patterns.CheckViewpoint(); !e.empty()) {
    return e;
  } else if (index_file.empty() && scene_config_dir.empty()) {
    return "index_file / scene_config_dir: expected at least one of them to be set";
  }
  if (!(rigid_tolerance > 0 && rigid_tolerance < 0.1)) {
    return StrCat("rigid_tolerance: expected a value in (0, 0.1), got ", rigid_tolerance);
  }
  if (!(min_overlap >= 0 && min_overlap <= 1)) {
    return StrCat("min_overlap: expected a fraction in [0, 1], got ", min_overlap);
  }
  if (!(overlap_radius_mr > 0))
    return StrCat("overlap_radius_mr: expected > 0, got ", overlap_radius_mr);
  for (double n : noise_levels_mr) {
    if (!(n >= 0)) return StrCat("noise_levels_mr: expected values >= 0, got ", n);
  }
  return "";
}

std::vector<BenchmarkLayoutField> BenchmarkLayoutFields() {
  using K = BenchmarkLayoutField::Kind;
  const BenchmarkPatterns P;
  const BenchmarkLayout L;
  std::vector<BenchmarkLayoutField> f;
  auto text = [&](const char* name, std::string def, std::vector<std::string> choices,
                  const char* doc) {
    f.push_back({name, K::kText, std::move(def), 0, 0, 0, std::move(choices), doc});
  };
  text("mode", "hribench", {"hribench", "patterns", "stanford"},
       "hribench: index.json + hribench scene configs (generator output); patterns: a copy of the "
       "real benchmark found through the other dataset.layout.* patterns (configs/datasets/"
       "tombari-real.yaml); stanford: Stanford range scans listed by a .conf (conf, "
       "reconstruction, min_pair_overlap; configs/datasets/stanford-scans.yaml)");
  text("models", P.models, {},
       "without scene configs: model files, {model} = name, e.g. '3D models/Stanford/{model}.ply'");
  text("scenes", P.scenes, {},
       "without scene configs: scene files with {scene} and optional {noise} (sigma in mr as "
       "written in the name), e.g. '3D models/Stanford/RandomViews/{scene}_{noise}.ply'");
  text("ground_truth", P.ground_truth, {},
       "without scene configs: T_scene_model .xf of {model} in {scene} (optional {noise}); a model "
       "is in a scene iff this file exists");
  text("scene_configs", P.scene_configs, {},
       "per-scene config files listing each scene's file, models and .xf, e.g. '3D models/"
       "Stanford/RandomViews/ConfigScene{scene}.ini'; empty: models + scenes + ground_truth");
  text("scene_config_format", SceneConfigFormatName(P.scene_config_format),
       SceneConfigFormatNames(),
       "tombari_ini: the real benchmark's [SCENE]/[MODELS] INI; hribench: scene/noise_mr/model "
       "lines");
  text("config_paths_base", P.config_paths_base, {},
       "folder, relative to dataset.root, that paths inside scene configs are relative to; empty: "
       "dataset.root");
  text("config_scene_file", P.config_scene_file, {},
       "file loaded for the scene a config lists ({dir}, {stem}, {ext} of the listed path; "
       "{noise}: one scene per noise version found), e.g. '{dir}/{stem}_{noise}{ext}'");
  text("config_model_file", P.config_model_file, {},
       "file loaded for a model a config lists ({dir}, {stem}, {ext} of the listed path)");
  f.push_back({"noise_levels",
               K::kTextList,
               "",
               0,
               0,
               0,
               {},
               "{noise} values to load as written in the file names, e.g. [0.1, 0.3]; each must "
               "exist; empty: all found"});
  f.push_back({"noise_mr",
               K::kReal,
               "",
               P.noise_mr,
               0,
               100,
               {},
               "noise sigma (mr) of scenes whose patterns have no {noise} (real sensor data: 0)"});
  f.push_back({"viewpoint",
               K::kRealList,
               "",
               0,
               -1e9,
               1e9,
               {},
               "sensor position [x, y, z] (scene units) that normals of clouds without faces are "
               "oriented towards; []: a PCD's VIEWPOINT header, the scanner for Stanford scans, "
               "else the origin (a view in camera frame). Meshes keep their face orientation"});
  text("conf", L.stanford.conf, {},
       "mode stanford: the .conf (camera/mesh/bmesh lines) listing the range scans and their "
       "poses, relative to dataset.root, e.g. 'dragon_side/dragonSideRight.conf'");
  text("reconstruction", L.stanford.reconstruction, {},
       "mode stanford: a model (mesh or cloud, .ply/.off/.pcd) in the .conf's common frame; "
       "every scan is then a scene of it; empty: scan-vs-scan pairs");
  f.push_back({"min_pair_overlap",
               K::kReal,
               "",
               L.stanford.min_pair_overlap,
               0,
               1,
               {},
               "mode stanford, scan pairs: least measured overlap (fraction of the model scan's "
               "sampled points within 3 mr of the scene scan) for a pair to be a scene"});
  f.push_back({"partners",
               K::kReal,
               "",
               static_cast<double>(L.stanford.partners),
               1,
               100,
               {},
               "mode stanford, scan pairs: each scan is the scene of this many best-overlapping "
               "other scans (1: its nearest neighbour in the turntable sequence)"});
  text("pose_convention", "transposed", {"transposed", "as_is"},
       "mode stanford: bmesh poses as p_common = R(q)^T p + t (transposed, what the Stanford "
       "data fit) or R(q) p + t (as_is)");
  text("resolution", MeshResolutionMethodName(L.resolution_method), MeshResolutionMethodNames(),
       "mesh resolution (mr) convention for models and scenes (thesis 5.1.4: mean edge length)");
  f.push_back({"min_overlap",
               K::kReal,
               "",
               L.min_overlap,
               0,
               1,
               {},
               "sanity check: least fraction of a model's sampled vertices that, moved by its "
               ".xf, lie near scene points (0: off)"});
  return f;
}

namespace {

void SetField(const std::string& name, const BenchmarkLayoutValue& v, BenchmarkLayout* L) {
  BenchmarkPatterns& P = L->patterns;
  if (name == "mode") {
    if (v.text != "hribench" && v.text != "patterns" && v.text != "stanford")
      throw Error(StrCat("expected hribench, patterns or stanford, got '", v.text, "'"));
    L->use_patterns = v.text == "patterns";
    L->use_stanford = v.text == "stanford";
  } else if (name == "viewpoint") {
    P.viewpoint = v.reals;
  } else if (name == "conf") {
    L->stanford.conf = v.text;
  } else if (name == "reconstruction") {
    L->stanford.reconstruction = v.text;
  } else if (name == "min_pair_overlap") {
    L->stanford.min_pair_overlap = v.real;
  } else if (name == "partners") {
    if (v.real != std::floor(v.real)) throw Error(StrCat("expected an integer, got ", v.real));
    L->stanford.partners = static_cast<int>(v.real);
  } else if (name == "pose_convention") {
    if (v.text != "transposed" && v.text != "as_is")
      throw Error(StrCat("expected transposed or as_is, got '", v.text, "'"));
    L->stanford.pose = v.text == "as_is" ? StanfordPoseConvention::kRotationAsIs
                                         : StanfordPoseConvention::kTransposed;
  } else if (name == "models") {
    P.models = v.text;
  } else if (name == "scenes") {
    P.scenes = v.text;
  } else if (name == "ground_truth") {
    P.ground_truth = v.text;
  } else if (name == "scene_configs") {
    P.scene_configs = v.text;
  } else if (name == "scene_config_format") {
    P.scene_config_format = ParseSceneConfigFormat(v.text);
  } else if (name == "config_paths_base") {
    P.config_paths_base = v.text;
  } else if (name == "config_scene_file") {
    P.config_scene_file = v.text;
  } else if (name == "config_model_file") {
    P.config_model_file = v.text;
  } else if (name == "noise_levels") {
    P.noise_levels = v.list;
  } else if (name == "noise_mr") {
    P.noise_mr = v.real;
  } else if (name == "resolution") {
    L->resolution_method = ParseMeshResolutionMethod(v.text);
  } else if (name == "min_overlap") {
    L->min_overlap = v.real;
  } else {
    throw Error("unknown benchmark layout field");
  }
}

}  // namespace

void SetBenchmarkLayoutField(const std::string& name, const BenchmarkLayoutValue& v,
                             BenchmarkLayout* L) {
  try {
    SetField(name, v, L);
  } catch (const Error& e) {
    throw Error(StrCat(name, ": ", e.what()));
  }
}

int BenchmarkDataset::FindModel(const std::string& n) const {
  for (size_t i = 0; i < models.size(); ++i) {
    if (models[i].name == n) return static_cast<int>(i);
  }
  return -1;
}

std::string BenchmarkDataset::Summary() const {
  size_t pts = 0, inst = 0;
  for (const auto& s : scenes) {
    pts += s.cloud.size();
    inst += s.instances.size();
  }
  return StrCat(name, ": ", models.size(), " models, ", scenes.size(), " scenes, ", inst,
                " instances, ", pts, " scene points, mr ", mesh_resolution, " (", ResolutionUsed(),
                ")");
}

std::string BenchmarkDataset::ResolutionUsed() const {
  const std::string asked = MeshResolutionMethodName(resolution_method);
  if (resolution_method != MeshResolutionMethod::kMeanEdgeLength) return asked;
  size_t without = 0;
  for (const auto& m : models) without += m.mesh.faces.empty() ? 1 : 0;
  if (without == 0) return asked;
  if (without == models.size())
    return StrCat(MeshResolutionMethodName(MeshResolutionMethod::kMeanNearestNeighbour),
                  " (models have no faces; ", asked, " was asked for)");
  return StrCat("mixed: ", asked, " for models with faces, ",
                MeshResolutionMethodName(MeshResolutionMethod::kMeanNearestNeighbour), " for the ",
                without, " without");
}

namespace {

struct SceneEntry {
  std::string config;      // resolved path
  double noise_mr = -1.0;  // from the index; -1 = take from the config
};

std::string Resolve(const std::string& root, const std::string& p) {
  if (p.empty()) return p;
  const fs::path path(p);
  return path.is_absolute() ? p : (fs::path(root) / path).lexically_normal().string();
}

void RequireFile(const std::string& path, const std::string& who) {
  if (!FileExists(path)) throw Error(StrCat(who, ": listed file '", path, "' does not exist"));
}

// Splits a config line into tokens; double quotes group a token with spaces.
std::vector<std::string> Tokens(const std::string& line, const std::string& where) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i >= line.size() || line[i] == '#') break;
    std::string tok;
    if (line[i] == '"') {
      const size_t close = line.find('"', i + 1);
      if (close == std::string::npos) throw Error(StrCat(where, ": unterminated quote"));
      tok = line.substr(i + 1, close - i - 1);
      i = close + 1;
    } else {
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])))
        tok += line[i++];
    }
    out.push_back(tok);
  }
  return out;
}

}  // namespace

BenchmarkSceneConfig ParseSceneConfig(std::string_view text_view, const std::string& path) {
  const std::string text(text_view);
  BenchmarkSceneConfig cfg;
  size_t pos = 0;
  int line_no = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const std::string where = StrCat(path, ":", line_no);
    const auto t = Tokens(line, where);
    if (t.empty()) {
      if (end == text.size()) break;
      continue;
    }
    if (t[0] == "scene") {
      if (t.size() != 2) throw Error(StrCat(where, ": scene: expected 'scene FILE'"));
      if (!cfg.scene.empty()) throw Error(StrCat(where, ": scene: given twice"));
      cfg.scene = t[1];
    } else if (t[0] == "noise_mr") {
      char* e = nullptr;
      cfg.noise_mr = t.size() == 2 ? std::strtod(t[1].c_str(), &e) : -1;
      if (t.size() != 2 || *e != '\0' || !(cfg.noise_mr >= 0) || !std::isfinite(cfg.noise_mr)) {
        throw Error(StrCat(where, ": noise_mr: expected one finite number >= 0"));
      }
    } else if (t[0] == "viewpoint") {
      Eigen::Vector3f v;
      bool ok = t.size() == 4;
      for (int k = 0; ok && k < 3; ++k) {
        char* e = nullptr;
        v[k] = std::strtof(t[k + 1].c_str(), &e);
        ok = *e == '\0' && std::isfinite(v[k]);
      }
      if (!ok)
        throw Error(StrCat(where, ": viewpoint: expected 'viewpoint X Y Z' (finite numbers)"));
      cfg.viewpoint = v;
    } else if (t[0] == "model") {
      if (t.size() != 4) throw Error(StrCat(where, ": model: expected 'model NAME FILE XF_FILE'"));
      cfg.models.push_back({t[1], t[2], t[3]});
    } else {
      throw Error(StrCat(where, ": unknown directive '", t[0],
                         "', expected scene, noise_mr, viewpoint or model"));
    }
    if (end == text.size()) break;
  }
  if (cfg.scene.empty()) throw Error(StrCat(path, ": no 'scene FILE' line"));
  if (cfg.models.empty()) throw Error(StrCat(path, ": no 'model NAME FILE XF_FILE' line"));
  return cfg;
}

namespace {

std::vector<SceneEntry> ListScenes(const BenchmarkLayout& L) {
  std::vector<SceneEntry> out;
  const std::string index = L.index_file.empty() ? "" : Resolve(L.root, L.index_file);
  if (!index.empty() && FileExists(index)) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(ReadFile(index));
    } catch (const nlohmann::json::parse_error& e) {
      throw Error(StrCat(index, ": byte ", e.byte, ": invalid JSON: ", e.what()));
    }
    if (!j.is_object() || !j.contains("scenes") || !j["scenes"].is_array()) {
      throw Error(StrCat(index, ": expected a JSON object with a 'scenes' array"));
    }
    for (size_t i = 0; i < j["scenes"].size(); ++i) {
      const auto& s = j["scenes"][i];
      if (!s.is_object() || !s.contains("config") || !s["config"].is_string()) {
        throw Error(StrCat(index, ": scenes[", i, "]: expected an object with a string 'config'"));
      }
      SceneEntry e;
      e.config = Resolve(L.root, s["config"].get<std::string>());
      if (s.contains("noise_mr")) {
        if (!s["noise_mr"].is_number())
          throw Error(StrCat(index, ": scenes[", i, "].noise_mr: expected a number"));
        e.noise_mr = s["noise_mr"].get<double>();
      }
      out.push_back(e);
    }
    return out;
  }
  const std::string dir = Resolve(L.root, L.scene_config_dir);
  if (dir.empty() || !fs::is_directory(dir)) {
    throw Error(StrCat(L.name.empty() ? L.root : L.name, ": neither the index file '", index,
                       "' nor the scene config folder '", dir, "' exists"));
  }
  for (const auto& ent : fs::recursive_directory_iterator(dir)) {
    if (!ent.is_regular_file()) continue;
    const std::string p = ent.path().string();
    if (p.size() >= L.scene_config_ext.size() &&
        p.compare(p.size() - L.scene_config_ext.size(), L.scene_config_ext.size(),
                  L.scene_config_ext) == 0) {
      out.push_back({p, -1.0});
    }
  }
  std::sort(out.begin(), out.end(),
            [](const SceneEntry& a, const SceneEntry& b) { return a.config < b.config; });
  if (out.empty())
    throw Error(StrCat(dir, ": no scene config files ending in '", L.scene_config_ext, "'"));
  return out;
}

bool NoiseSelected(const BenchmarkLayout& L, double noise) {
  if (L.noise_levels_mr.empty()) return true;
  for (double n : L.noise_levels_mr) {
    if (std::abs(n - noise) < 1e-9) return true;
  }
  return false;
}

}  // namespace

BenchmarkSceneConfig ParseTombariSceneIni(std::string_view text_view, const std::string& label) {
  const std::string text(text_view);
  auto lower = [](std::string v) {
    for (char& c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return v;
  };
  auto trim = [](const std::string& v) {
    size_t b = 0, e = v.size();
    while (b < e && std::isspace(static_cast<unsigned char>(v[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(v[e - 1]))) --e;
    return v.substr(b, e - b);
  };
  // The readers join these paths onto the dataset folder without a separator, and the files
  // were written on Windows (backslashes possible): make them root-relative with '/'.
  auto path = [](std::string v) {
    std::replace(v.begin(), v.end(), '\\', '/');
    std::string out;
    for (char c : v) {
      if (c == '/' && (out.empty() || out.back() == '/')) continue;  // leading or "\\\\"
      out += c;
    }
    return out;
  };
  struct Entry {
    std::string value;
    int line;
  };
  std::map<std::string, std::map<std::string, Entry>> sections;
  std::string section;
  size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.size() >= 3 && static_cast<unsigned char>(line[0]) == 0xEF && line_no == 1 &&
        line.compare(0, 3, "\xEF\xBB\xBF") == 0) {
      line = trim(line.substr(3));  // UTF-8 byte order mark
    }
    if (line.empty() || line[0] == ';' || line[0] == '#') continue;
    const std::string where = StrCat(label, ":", line_no);
    if (line[0] == '[') {
      if (line.back() != ']') throw Error(StrCat(where, ": expected '[SECTION]'"));
      section = lower(trim(line.substr(1, line.size() - 2)));
      continue;
    }
    size_t sep = line.find('=');
    if (sep == std::string::npos) sep = line.find(':');
    if (sep == std::string::npos || sep == 0)
      throw Error(StrCat(where, ": expected 'key=value' or '[SECTION]'"));
    if (section.empty()) throw Error(StrCat(where, ": key outside of any [SECTION]"));
    std::string value = trim(line.substr(sep + 1));
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
      value = value.substr(1, value.size() - 2);
    sections[section][lower(trim(line.substr(0, sep)))] = {value, line_no};
  }
  auto get = [&](const std::string& sec, const std::string& key) -> const Entry* {
    auto s = sections.find(sec);
    if (s == sections.end()) return nullptr;
    auto k = s->second.find(key);
    return k == s->second.end() ? nullptr : &k->second;
  };
  BenchmarkSceneConfig cfg;
  const Entry* scene = get("scene", "path");
  if (scene) cfg.scene = path(scene->value);
  if (cfg.scene.empty()) throw Error(StrCat(label, ": no [SCENE] path=FILE"));
  const Entry* number = get("models", "number");
  if (!number) throw Error(StrCat(label, ": no [MODELS] number=N"));
  char* e = nullptr;
  const long n = std::strtol(number->value.c_str(), &e, 10);
  if (number->value.empty() || *e != '\0' || n < 1 || n > 100000) {
    throw Error(StrCat(label, ":", number->line, ": [MODELS] number: expected a count >= 1, got '",
                       number->value, "'"));
  }
  for (long i = 0; i < n; ++i) {
    const std::string mk = StrCat("model_", i), gk = StrCat("model_", i, "_groundtruth");
    const Entry* m = get("models", mk);
    const Entry* g = get("models", gk);
    BenchmarkSceneConfig::Model model;
    if (m) model.file = path(m->value);
    if (g) model.xf = path(g->value);
    if (model.file.empty() || model.xf.empty()) {
      throw Error(StrCat(label, ": [MODELS] number is ", n, " but ", model.file.empty() ? mk : gk,
                         " is missing"));
    }
    model.name = fs::path(model.file).stem().string();
    if (model.name.empty()) {
      throw Error(StrCat(label, ":", m->line, ": [MODELS] ", mk, ": expected a file, got '",
                         m->value, "'"));
    }
    cfg.models.push_back(std::move(model));
  }
  return cfg;
}

namespace {

// A scene to load, every path resolved.
struct PendingScene {
  std::string name, config, scene;  // config may be "" (pattern layout without configs)
  double noise_mr = 0.0;
  std::vector<BenchmarkSceneConfig::Model> models;  // name, resolved model file and .xf
  std::optional<Eigen::Vector3f> viewpoint;         // the scene config's, if any
};

double ParseNoise(const std::string& token, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (token.empty() || *end != '\0' || !(v >= 0) || !std::isfinite(v))
    throw Error(StrCat(where, ": noise level '", token, "' is not a number >= 0"));
  return v;
}

// {dir}, {stem}, {ext} of a listed path ("a/b/Scene3.ply" -> "a/b", "Scene3", ".ply").
std::map<std::string, std::string> PathParts(const std::string& p) {
  const fs::path path(p);
  std::string dir = path.parent_path().generic_string();
  return {{"dir", dir.empty() ? "." : dir},
          {"stem", path.stem().string()},
          {"ext", path.extension().string()}};
}

bool ListedLevel(const BenchmarkPatterns& P, const std::string& token) {
  return P.noise_levels.empty() ||
         std::find(P.noise_levels.begin(), P.noise_levels.end(), token) != P.noise_levels.end();
}

// Files matching `pattern` (root-relative), restricted to the listed noise levels; each listed
// level must have at least one file. `fixed` placeholders match only their value.
std::vector<PatternMatch> MatchWithLevels(const BenchmarkLayout& L, const std::string& pattern,
                                          const std::string& field,
                                          const std::map<std::string, std::string>& fixed) {
  const BenchmarkPatterns& P = L.patterns;
  std::vector<PatternMatch> out;
  const bool has_noise = pattern.find("{noise}") != std::string::npos;
  if (!has_noise || P.noise_levels.empty()) {
    out = MatchPathPattern(L.root, pattern, field, fixed);
  } else {
    for (const std::string& level : P.noise_levels) {
      auto f = fixed;
      f["noise"] = level;
      try {
        for (auto& m : MatchPathPattern(L.root, pattern, field, f)) out.push_back(std::move(m));
      } catch (const Error& e) {
        throw Error(StrCat(e.what(), " (noise level ", level, " is listed in ", P.field_prefix,
                           "noise_levels)"));
      }
    }
  }
  return out;
}

// Orders scenes by noise level, then by name, the way the benchmark numbers them.
void SortScenes(std::vector<PendingScene>* scenes) {
  std::stable_sort(scenes->begin(), scenes->end(),
                   [](const PendingScene& a, const PendingScene& b) {
                     if (a.noise_mr != b.noise_mr) return a.noise_mr < b.noise_mr;
                     return NaturalLess(a.name, b.name);
                   });
}

std::vector<PendingScene> ListPatternScenes(const BenchmarkLayout& L) {
  const BenchmarkPatterns& P = L.patterns;
  const std::string& F = P.field_prefix;
  std::vector<PendingScene> out;
  if (!P.scene_configs.empty()) {
    const std::string base =
        Resolve(L.root, P.config_paths_base.empty() ? "." : P.config_paths_base);
    for (const PatternMatch& c : MatchWithLevels(L, P.scene_configs, F + "scene_configs", {})) {
      BenchmarkSceneConfig cfg = P.scene_config_format == SceneConfigFormat::kTombariIni
                                     ? ParseTombariSceneIni(ReadFile(c.path), c.path)
                                     : ParseSceneConfig(ReadFile(c.path), c.path);
      std::vector<BenchmarkSceneConfig::Model> models;
      for (const auto& m : cfg.models) {
        const std::string file =
            ExpandPathPattern(P.config_model_file, PathParts(m.file), F + "config_model_file");
        models.push_back({m.name, Resolve(base, file), Resolve(base, m.xf)});
      }
      const std::string name = fs::path(cfg.scene).stem().string();
      auto parts = PathParts(cfg.scene);
      double config_noise = P.noise_mr;
      if (P.scene_config_format == SceneConfigFormat::kHribench) {
        config_noise = cfg.noise_mr;
      } else if (c.captures.count("noise")) {
        config_noise = ParseNoise(c.captures.at("noise"), c.path);
      }
      if (P.config_scene_file.find("{noise}") == std::string::npos) {
        out.push_back(
            {name, c.path,
             Resolve(base, ExpandPathPattern(P.config_scene_file, parts, F + "config_scene_file")),
             config_noise, models, std::nullopt});
        continue;
      }
      // One scene per noise version of the listed file, found next to it.
      parts["noise"] = "{noise}";
      const std::string noisy =
          ExpandPathPattern(P.config_scene_file, parts, F + "config_scene_file");
      // Root-relative pattern of the noisy versions; placeholder braces in the listed path itself
      // would be taken as placeholders, which no real file name has.
      const std::string rel_base = P.config_paths_base.empty() ? "" : P.config_paths_base + "/";
      std::vector<PatternMatch> versions;
      try {
        versions = MatchWithLevels(L, rel_base + noisy, F + "config_scene_file", {});
      } catch (const Error& e) {
        throw Error(StrCat(c.path, ": scene '", cfg.scene, "': ", e.what()));
      }
      for (const PatternMatch& v : versions) {
        const std::string token = v.captures.at("noise");
        if (!ListedLevel(P, token)) continue;
        out.push_back({name, c.path, v.path, ParseNoise(token, v.path), models, std::nullopt});
      }
    }
  } else {
    std::map<std::string, std::string> model_files;  // name -> file, sorted by name
    for (const PatternMatch& m : MatchPathPattern(L.root, P.models, F + "models")) {
      const std::string& name = m.captures.at("model");
      auto [it, inserted] = model_files.emplace(name, m.path);
      if (!inserted) {
        throw Error(StrCat(F, "models: pattern '", P.models, "' gives two files for model '", name,
                           "': '", it->second, "' and '", m.path, "'"));
      }
    }
    for (const PatternMatch& sm : MatchWithLevels(L, P.scenes, F + "scenes", {})) {
      PendingScene sc;
      sc.name = sm.captures.at("scene");
      sc.scene = sm.path;
      sc.noise_mr = P.noise_mr;
      if (sm.captures.count("noise")) {
        if (!ListedLevel(P, sm.captures.at("noise"))) continue;
        sc.noise_mr = ParseNoise(sm.captures.at("noise"), sm.path);
      }
      std::string tried;
      for (const auto& [model, file] : model_files) {
        auto values = sm.captures;
        values["model"] = model;
        const std::string xf =
            Resolve(L.root, ExpandPathPattern(P.ground_truth, values, F + "ground_truth"));
        if (tried.empty()) tried = xf;
        if (FileExists(xf)) sc.models.push_back({model, file, xf});
      }
      if (sc.models.empty()) {
        throw Error(StrCat(sm.path, ": no model is in this scene: ", F, "ground_truth '",
                           P.ground_truth, "' names no existing file for any of the ",
                           model_files.size(), " models of ", F, "models (e.g. '", tried, "')"));
      }
      out.push_back(std::move(sc));
    }
  }
  SortScenes(&out);
  return out;
}

}  // namespace

double InstanceOverlap(const std::vector<Eigen::Vector3f>& V, const Rigid3d& T_scene_model,
                       const KdTree& scene_tree, float radius, size_t max_samples) {
  const size_t n = std::min(max_samples, V.size());
  if (n == 0) return 0.0;
  size_t hit = 0;
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f q = (T_scene_model * V[k * V.size() / n].cast<double>()).cast<float>();
    if (scene_tree.AnyWithin(q, radius)) ++hit;
  }
  return static_cast<double>(hit) / static_cast<double>(n);
}

void OrientNormals(const BenchmarkPatterns& P, bool has_faces, bool has_file_normals,
                   const std::optional<Eigen::Vector3f>& file_viewpoint, NormalOrientation* rule,
                   Eigen::Vector3f* viewpoint) {
  *viewpoint = Eigen::Vector3f::Zero();
  if (has_faces) {
    *rule = NormalOrientation::kFaces;
  } else if (has_file_normals) {
    *rule = NormalOrientation::kFileNormals;
  } else if (file_viewpoint) {
    *rule = NormalOrientation::kPcdViewpoint;
    *viewpoint = *file_viewpoint;
  } else if (P.viewpoint.size() == 3) {
    *rule = NormalOrientation::kLayoutViewpoint;
    *viewpoint = Eigen::Vector3d(P.viewpoint[0], P.viewpoint[1], P.viewpoint[2]).cast<float>();
  } else {
    *rule = NormalOrientation::kOrigin;
  }
}

BenchmarkDataset LoadBenchmark(const BenchmarkLayout& L) {
  const std::string err = L.Check();
  if (!err.empty()) throw Error(StrCat("benchmark layout ", L.name, ": ", err));
  if (!fs::is_directory(L.root))
    throw Error(StrCat("benchmark layout ", L.name, ": root '", L.root, "' is not a folder"));
  if (L.use_stanford) return internal::LoadStanfordBenchmark(L);
  BenchmarkDataset ds;
  ds.name = L.name;
  ds.root = L.root;
  ds.resolution_method = L.resolution_method;

  // List the scenes first (cheap), then load each model once, then the scenes.
  std::vector<PendingScene> pending;
  if (L.use_patterns) {
    for (PendingScene& p : ListPatternScenes(L)) {
      if (!NoiseSelected(L, p.noise_mr)) continue;
      pending.push_back(std::move(p));
      if (L.max_scenes > 0 && pending.size() >= L.max_scenes) break;
    }
  } else {
    for (const SceneEntry& e : ListScenes(L)) {
      RequireFile(e.config, L.name.empty() ? L.root : L.name);
      BenchmarkSceneConfig cfg = ParseSceneConfig(ReadFile(e.config), e.config);
      if (e.noise_mr >= 0 && std::abs(e.noise_mr - cfg.noise_mr) > 1e-9) {
        throw Error(StrCat(e.config, ": noise_mr ", cfg.noise_mr, " disagrees with the index (",
                           e.noise_mr, ")"));
      }
      if (!NoiseSelected(L, cfg.noise_mr)) continue;
      PendingScene p;
      p.name = fs::path(e.config).stem().string();
      p.config = e.config;
      p.scene = Resolve(L.root, cfg.scene);
      p.noise_mr = cfg.noise_mr;
      p.viewpoint = cfg.viewpoint;
      for (const auto& m : cfg.models)
        p.models.push_back({m.name, Resolve(L.root, m.file), Resolve(L.root, m.xf)});
      pending.push_back(std::move(p));
      if (L.max_scenes > 0 && pending.size() >= L.max_scenes) break;
    }
  }
  std::map<std::string, std::string> model_files;
  for (const auto& p : pending) {
    const std::string& who = p.config.empty() ? p.scene : p.config;
    for (const auto& m : p.models) {
      auto [it, inserted] = model_files.emplace(m.name, m.file);
      if (!inserted && it->second != m.file) {
        throw Error(StrCat(who, ": model ", m.name, " is '", m.file, "' here but '", it->second,
                           "' in an earlier scene config"));
      }
    }
  }
  double mr_sum = 0.0;
  for (const auto& [name, file] : model_files) {  // std::map: sorted by name
    RequireFile(file, StrCat("model ", name));
    MeshReadResult r = ReadMesh(file);
    BenchmarkModel m;
    m.name = name;
    m.path = file;
    m.mesh = std::move(r.mesh);
    m.mesh.name = name;
    m.dropped_nan = r.dropped_nan;
    if (r.normals.size() == m.mesh.vertices.size()) m.normals = std::move(r.normals);
    OrientNormals(L.patterns, !m.mesh.faces.empty(), !m.normals.empty(), r.viewpoint,
                  &m.normal_orientation, &m.viewpoint);
    if (m.mesh.vertices.size() < 2)
      throw Error(StrCat(file, ": model has fewer than 2 valid vertices"));
    m.mesh_resolution = MeshResolution(m.mesh, L.resolution_method);
    mr_sum += m.mesh_resolution;
    ds.models.push_back(std::move(m));
  }
  if (!ds.models.empty()) ds.mesh_resolution = mr_sum / static_cast<double>(ds.models.size());

  ds.scenes.resize(pending.size());
  ParallelFor(pending.size(), L.threads, [&](size_t pi) {
    const PendingScene& p = pending[pi];
    BenchmarkScene& s = ds.scenes[pi];
    const std::string& who = p.config.empty() ? p.scene : p.config;
    s.config_path = p.config;
    s.name = p.name;
    s.path = p.scene;
    s.noise_mr = p.noise_mr;
    RequireFile(s.path, who);
    CloudReadResult c = ReadCloud(s.path);
    s.dropped_nan = c.dropped_nan;
    s.cloud = std::move(c.cloud);
    s.faces = std::move(c.faces);
    if (s.cloud.normals.size() != s.cloud.points.size()) s.cloud.normals.clear();
    OrientNormals(L.patterns, !s.faces.empty(), s.cloud.has_normals(), c.viewpoint,
                  &s.normal_orientation, &s.viewpoint);
    if (p.viewpoint) s.viewpoint = *p.viewpoint;
    if (s.cloud.organised()) {  // organised PCD: the benchmark wants valid points only
      PointCloud dense;
      for (size_t i = 0; i < s.cloud.size(); ++i) {
        if (!s.cloud.points[i].allFinite()) continue;
        dense.points.push_back(s.cloud.points[i]);
        if (s.cloud.has_normals()) dense.normals.push_back(s.cloud.normals[i]);
        if (s.cloud.has_colors()) dense.colors.push_back(s.cloud.colors[i]);
      }
      s.cloud = std::move(dense);
    }
    if (s.cloud.empty()) throw Error(StrCat(s.path, ": scene has no valid points"));
    s.mesh_resolution =
        (L.resolution_method == MeshResolutionMethod::kMeanEdgeLength && !s.faces.empty())
            ? MeanEdgeLength(s.cloud.points, s.faces)
            : MeanNearestNeighbourDistance(s.cloud.points, 20000);
    std::unique_ptr<KdTree> tree;
    if (L.min_overlap > 0) tree = std::make_unique<KdTree>(s.cloud.points);
    for (const auto& m : p.models) {
      BenchmarkInstance inst;
      inst.model = m.name;
      inst.model_index = ds.FindModel(m.name);
      HRIBENCH_CHECK(inst.model_index >= 0);
      inst.xf_path = m.xf;
      RequireFile(inst.xf_path, who);
      inst.T_scene_model = ReadXf(inst.xf_path, L.rigid_tolerance);
      if (tree) {
        const BenchmarkModel& bm = ds.models[inst.model_index];
        const float radius =
            static_cast<float>(bm.mesh_resolution * (L.overlap_radius_mr + 3.0 * s.noise_mr));
        inst.overlap = InstanceOverlap(bm.mesh.vertices, inst.T_scene_model, *tree, radius);
        if (inst.overlap < L.min_overlap) {
          throw Error(StrCat(inst.xf_path, ": model ", m.name,
                             " moved by this T_scene_model overlaps scene ", s.path, " on only ",
                             inst.overlap * 100.0, "% of its sampled vertices (radius ", radius,
                             ", expected >= ", L.min_overlap * 100.0, "%)"));
        }
      }
      s.instances.push_back(inst);
    }
  });
  return ds;
}

}  // namespace hribench::cloud
