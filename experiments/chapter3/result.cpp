#include "experiments/chapter3/result.h"

namespace hribench::exp::ch3 {
namespace {

using nlohmann::json;

json ScoreJson(const ImageClefScores& s) {
  return {{"score", s.score},
          {"score_thresholded", s.score_thresholded},
          {"unclassified", s.unclassified}};
}
ImageClefScores ScoreFromJson(const json& j) {
  ImageClefScores s;
  s.score = j.at("score").get<int>();
  s.score_thresholded = j.at("score_thresholded").get<int>();
  s.unclassified = j.at("unclassified").get<int>();
  return s;
}

json DescriptorJson(const DescriptorResult& d, const std::vector<std::string>& tests) {
  json jt = json::object();
  for (size_t t = 0; t < tests.size(); ++t) {
    jt[tests[t]] = d.test[t].accuracy;
    jt[tests[t] + "_imageclef"] = ScoreJson(d.test[t].imageclef);
  }
  return {{"name", d.name},
          {"modality", d.modality},
          {"dictionary_size", d.dictionary_size},
          {"level", d.level},
          {"division", d.division},
          {"size", d.size},
          {"cv_mean", d.cv_mean},
          {"cv_std", d.cv_std},
          {"cv_folds", d.cv_folds},
          {"test", jt}};
}
DescriptorResult DescriptorFromJson(const json& j, const std::vector<std::string>& tests) {
  DescriptorResult d;
  d.name = j.at("name").get<std::string>();
  d.modality = j.at("modality").get<std::string>();
  d.dictionary_size = j.at("dictionary_size").get<int>();
  d.level = j.at("level").get<int>();
  d.division = j.at("division").get<std::string>();
  d.size = j.at("size").get<int>();
  d.cv_mean = j.at("cv_mean").get<double>();
  d.cv_std = j.at("cv_std").get<double>();
  d.cv_folds = j.at("cv_folds").get<std::vector<double>>();
  for (const auto& n : tests)
    d.test.push_back(
        {j.at("test").at(n).get<double>(), ScoreFromJson(j.at("test").at(n + "_imageclef"))});
  return d;
}

json CombinationJson(const CombinationResult& c, const std::vector<std::string>& tests) {
  json j = {{"kind", c.kind}, {"a", c.a}, {"b", c.b}, {"size_a", c.size_a}, {"size_b", c.size_b}};
  for (size_t t = 0; t < tests.size(); ++t) {
    const CombinationTest& e = c.test[t];
    j[tests[t]] = {{"a", e.a},
                   {"b", e.b},
                   {"clc", e.clc},
                   {"dlc", e.dlc},
                   {"dlc_imageclef", ScoreJson(e.dlc_imageclef)}};
  }
  return j;
}
CombinationResult CombinationFromJson(const json& j, const std::vector<std::string>& tests) {
  CombinationResult c;
  c.kind = j.at("kind").get<std::string>();
  c.a = j.at("a").get<std::string>();
  c.b = j.at("b").get<std::string>();
  c.size_a = j.at("size_a").get<int>();
  c.size_b = j.at("size_b").get<int>();
  for (const auto& n : tests) {
    const json& e = j.at(n);
    c.test.push_back({e.at("a").get<double>(), e.at("b").get<double>(), e.at("clc").get<double>(),
                      e.at("dlc").get<double>(), ScoreFromJson(e.at("dlc_imageclef"))});
  }
  return c;
}

json TimingsJson(const FrameTimings& f, const std::vector<std::string>& tests) {
  json j = json::object();
  if (!f.measured) return j;
  json phases = json::array();
  for (const auto& p : f.phases)
    phases.push_back(
        {{"phase", p.phase}, {"parameter", p.parameter}, {"wall_s", p.wall_s}, {"cpu_s", p.cpu_s}});
  json sv = json::object();
  for (const auto& [key, c] : f.classify_support_vectors)
    sv[key] = {{"descriptor", c.descriptor}, {"support_vectors", c.support_vectors}};
  j["phases"] = phases;
  j["classify_support_vectors"] = sv;
  if (f.dlc_frame) {
    const DlcFrameTiming& d = *f.dlc_frame;
    json per_threads = json::array();
    for (const auto& [th, wall] : d.per_threads)
      per_threads.push_back({{"threads", th}, {"wall_s", wall}});
    json acc = json::object();
    for (size_t t = 0; t < tests.size(); ++t) acc[tests[t]] = d.accuracy[t];
    j["dlc_frame"] = {{"descriptor", d.descriptor},
                      {"size", d.size},
                      {"support_vectors", d.support_vectors},
                      {"per_threads", per_threads},
                      {"accuracy", acc}};
  }
  j["machine"] = f.machine;
  j["frames"] = f.frames;
  j["load_average"] = {f.load_before, f.load_after};
  return j;
}
FrameTimings TimingsFromJson(const json& j, const std::vector<std::string>& tests) {
  FrameTimings f;
  if (!j.contains("phases")) return f;
  f.measured = true;
  for (const auto& p : j.at("phases"))
    f.phases.push_back({p.at("phase").get<std::string>(), p.at("parameter").get<std::string>(),
                        p.at("wall_s").get<double>(), p.at("cpu_s").get<double>()});
  if (j.contains("classify_support_vectors"))
    for (const auto& [key, c] : j.at("classify_support_vectors").items())
      f.classify_support_vectors[key] = {c.at("descriptor").get<std::string>(),
                                         c.at("support_vectors").get<size_t>()};
  if (j.contains("dlc_frame")) {
    const json& d = j.at("dlc_frame");
    DlcFrameTiming t;
    t.descriptor = d.at("descriptor").get<std::string>();
    t.size = d.at("size").get<int>();
    t.support_vectors = d.at("support_vectors").get<size_t>();
    for (const auto& p : d.at("per_threads"))
      t.per_threads.emplace_back(p.at("threads").get<int>(), p.at("wall_s").get<double>());
    for (const auto& n : tests) t.accuracy.push_back(d.at("accuracy").at(n).get<double>());
    f.dlc_frame = t;
  }
  f.machine = j.at("machine").get<std::string>();
  f.frames = j.at("frames").get<size_t>();
  f.load_before = j.at("load_average").at(0).get<double>();
  f.load_after = j.at("load_average").at(1).get<double>();
  return f;
}

}  // namespace

json ToJson(const Chapter3Result& r) {
  json desc = json::array(), sel = json::array(), comb = json::array(), pca = json::array();
  for (const auto& d : r.descriptors) desc.push_back(DescriptorJson(d, r.tests));
  for (const auto& s : r.selected)
    sel.push_back({{"id", s.id},
                   {"descriptor", s.descriptor},
                   {"interval", s.interval},
                   {"weight", s.weight}});
  for (const auto& c : r.combinations) comb.push_back(CombinationJson(c, r.tests));
  for (const auto& p : r.pca) {
    json j = {{"k", p.k}, {"cv_mean", p.cv_mean}, {"cv_std", p.cv_std}};
    for (size_t t = 0; t < r.tests.size(); ++t) j[r.tests[t]] = p.test[t];
    pca.push_back(j);
  }
  const StepSeconds& s = r.timing_s;
  json out = {{"categories", r.categories},
              {"tests", r.tests},
              {"train_frames", r.train_frames},
              {"test_frames", r.test_frames},
              {"descriptors", desc},
              {"selected", sel},
              {"combinations", comb},
              {"pca", pca},
              {"fold_class_counts", r.fold_class_counts},
              {"frame_timings", TimingsJson(r.frame_timings, r.tests)},
              {"timing_s",
               {{"dictionaries", s.dictionaries},
                {"words", s.words},
                {"distances", s.distances},
                {"single", s.single},
                {"combinations", s.combinations},
                {"frame_timings", s.frame_timings},
                {"pca", s.pca},
                {"total", s.total}}}};
  if (!r.classifier.empty()) out["classifier"] = r.classifier;
  if (r.continual) {  // absent at the defaults: their records are unchanged
    json steps = json::array();
    for (const ContinualStep& st : r.continual->steps) {
      json j = {{"after", st.after},
                {"frames", st.frames},
                {"basis", st.basis},
                {"batch_basis", st.batch_basis},
                {"update_s", st.update_s},
                {"refit_s", st.refit_s},
                {"batch_retrain_s", st.batch_retrain_s}};
      for (size_t t = 0; t < r.tests.size(); ++t)
        j[r.tests[t]] = {
            {"online", st.online.at(t)}, {"refit", st.refit.at(t)}, {"batch", st.batch.at(t)}};
      steps.push_back(j);
    }
    out["continual"] = {{"descriptor", r.continual->descriptor}, {"steps", steps}};
  }
  return out;
}

Chapter3Result Chapter3ResultFromJson(const json& j) {
  Chapter3Result r;
  r.categories = j.at("categories").get<std::vector<std::string>>();
  r.tests = j.at("tests").get<std::vector<std::string>>();
  r.train_frames = j.at("train_frames").get<size_t>();
  r.test_frames = j.at("test_frames").get<size_t>();
  for (const auto& d : j.at("descriptors")) r.descriptors.push_back(DescriptorFromJson(d, r.tests));
  for (const auto& s : j.at("selected"))
    r.selected.push_back({s.at("id").get<std::string>(), s.at("descriptor").get<size_t>(),
                          s.at("interval").get<int>(), s.at("weight").get<double>()});
  for (const auto& c : j.at("combinations"))
    r.combinations.push_back(CombinationFromJson(c, r.tests));
  for (const auto& p : j.at("pca")) {
    PcaResult q;
    q.k = p.at("k").get<int>();
    q.cv_mean = p.at("cv_mean").get<double>();
    q.cv_std = p.at("cv_std").get<double>();
    for (const auto& n : r.tests) q.test.push_back(p.at(n).get<double>());
    r.pca.push_back(q);
  }
  r.fold_class_counts = j.at("fold_class_counts").get<std::vector<std::vector<int>>>();
  if (j.contains("frame_timings"))
    r.frame_timings = TimingsFromJson(j.at("frame_timings"), r.tests);
  if (j.contains("classifier")) r.classifier = j.at("classifier").get<std::string>();
  if (j.contains("continual")) {
    ContinualResult c;
    c.descriptor = j.at("continual").at("descriptor").get<std::string>();
    for (const json& s : j.at("continual").at("steps")) {
      ContinualStep st;
      st.after = s.at("after").get<std::string>();
      st.frames = s.at("frames").get<int>();
      st.basis = s.at("basis").get<int>();
      // Records of branch issue-19's first hookup lack it (-1: shown empty).
      st.batch_basis = s.contains("batch_basis") ? s.at("batch_basis").get<int>() : -1;
      st.update_s = s.at("update_s").get<double>();
      st.refit_s = s.at("refit_s").get<double>();
      st.batch_retrain_s = s.at("batch_retrain_s").get<double>();
      for (const auto& n : r.tests) {
        st.online.push_back(s.at(n).at("online").get<double>());
        st.refit.push_back(s.at(n).at("refit").get<double>());
        st.batch.push_back(s.at(n).at("batch").get<double>());
      }
      c.steps.push_back(std::move(st));
    }
    r.continual = std::move(c);
  }
  const json& s = j.at("timing_s");
  r.timing_s = {s.at("dictionaries").get<double>(), s.at("words").get<double>(),
                s.at("distances").get<double>(),    s.at("single").get<double>(),
                s.at("combinations").get<double>(), s.at("frame_timings").get<double>(),
                s.at("pca").get<double>(),          s.at("total").get<double>()};
  return r;
}

}  // namespace hribench::exp::ch3
