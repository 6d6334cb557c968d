#include "idl/files/config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cstdint>
#include <type_traits>
#include <variant>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

namespace swarm::runfiles {

namespace cfg = core::config;

ConfigError::ConfigError(std::string file, std::string field, std::string message)
    : std::runtime_error(field.empty() ? file + ": " + message
                                       : file + ": " + field + ": " + message),
      file_(std::move(file)),
      field_(std::move(field)),
      message_(std::move(message)) {}

namespace {

// Strict reading: every map is read through a MapReader that records which keys were used, so
// Finish() can reject the unknown ones; every value is checked for its type.
class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& message) const {
    throw ConfigError(file_, field, message);
  }

  double Number(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(path, "must be a number");
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(path, "must be a number, got '" + n.Scalar() + "'");
    }
  }
  long long Integer(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(path, "must be an integer");
    try {
      return n.as<long long>();
    } catch (const YAML::Exception&) {
      Fail(path, "must be an integer, got '" + n.Scalar() + "'");
    }
  }
  int Int(const YAML::Node& n, const std::string& path) const {
    const long long v = Integer(n, path);
    if (v < -2147483647LL || v > 2147483647LL) Fail(path, "integer out of range");
    return static_cast<int>(v);
  }
  bool Bool(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(path, "must be true or false");
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      Fail(path, "must be true or false, got '" + n.Scalar() + "'");
    }
  }
  std::string String(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(path, "must be a string");
    return n.Scalar();
  }
  std::vector<double> Numbers(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence()) Fail(path, "must be a list of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      out.push_back(Number(n[i], path + "[" + std::to_string(i) + "]"));
    }
    return out;
  }
  Eigen::Vector2d Vec2(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence() || n.size() != 2) Fail(path, "must be a list of two numbers [x, y]");
    return {Number(n[0], path + "[0]"), Number(n[1], path + "[1]")};
  }
  template <typename Enum, typename FromName>
  Enum Name(const YAML::Node& n, const std::string& path, FromName from_name,
            const char* allowed) const {
    const std::string s = String(n, path);
    const std::optional<Enum> e = from_name(s);
    if (!e) Fail(path, "unknown value '" + s + "' (expected one of " + allowed + ")");
    return *e;
  }

  const std::string& File() const { return file_; }

 private:
  std::string file_;
};

class MapReader {
 public:
  MapReader(const Parser& parser, const YAML::Node& node, std::string path)
      : parser_(parser), node_(node), path_(std::move(path)) {
    if (!node_.IsMap()) parser_.Fail(path_.empty() ? "(top level)" : path_, "must be a mapping");
  }
  // The child `key` if present (and marks it used).
  std::optional<YAML::Node> Get(const char* key) {
    used_.insert(key);
    const YAML::Node child = node_[key];
    if (!child.IsDefined()) return std::nullopt;
    return child;
  }
  YAML::Node Require(const char* key) {
    std::optional<YAML::Node> child = Get(key);
    if (!child) parser_.Fail(Path(key), "missing required field");
    return *child;
  }
  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  void Number(const char* key, double* out) {
    if (auto n = Get(key)) *out = parser_.Number(*n, Path(key));
  }
  void Int(const char* key, int* out) {
    if (auto n = Get(key)) *out = parser_.Int(*n, Path(key));
  }
  void Bool(const char* key, bool* out) {
    if (auto n = Get(key)) *out = parser_.Bool(*n, Path(key));
  }
  void Int64(const char* key, std::int64_t* out) {
    if (auto n = Get(key)) *out = parser_.Integer(*n, Path(key));
  }
  // Every field of a FieldSpec table.
  template <typename Struct>
  void Fields(const std::vector<cfg::FieldSpec<Struct>>& fields, Struct* out) {
    for (const cfg::FieldSpec<Struct>& f : fields) {
      std::visit(
          [&](auto member) {
            using T = std::remove_reference_t<decltype(out->*member)>;
            if constexpr (std::is_same_v<T, double>) Number(f.key, &(out->*member));
            if constexpr (std::is_same_v<T, int>) Int(f.key, &(out->*member));
            if constexpr (std::is_same_v<T, std::int64_t>) Int64(f.key, &(out->*member));
            if constexpr (std::is_same_v<T, bool>) Bool(f.key, &(out->*member));
          },
          f.member);
    }
  }
  void String(const char* key, std::string* out) {
    if (auto n = Get(key)) *out = parser_.String(*n, Path(key));
  }
  void Vec2(const char* key, Eigen::Vector2d* out) {
    if (auto n = Get(key)) *out = parser_.Vec2(*n, Path(key));
  }
  void Numbers(const char* key, std::vector<double>* out) {
    if (auto n = Get(key)) *out = parser_.Numbers(*n, Path(key));
  }
  // Rejects keys that no reader asked for.
  void Finish() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      if (!used_.count(key)) parser_.Fail(Path(key), "unknown field");
    }
  }

 private:
  const Parser& parser_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> used_;
};

std::string Indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

cfg::RobotConfig ParseRobot(const Parser& p, const YAML::Node& n, const std::string& path) {
  cfg::RobotConfig r;
  MapReader m(p, n, path);
  m.Vec2("offset_m", &r.offset_m);
  m.Number("radius_m", &r.radius_m);
  m.Finish();
  return r;
}

cfg::FormationConfig ParseFormation(const Parser& p, const YAML::Node& n, const std::string& path) {
  cfg::FormationConfig f;
  MapReader m(p, n, path);
  m.Vec2("start_m", &f.start_m);
  m.Vec2("goal_m", &f.goal_m);
  m.Number("start_heading_rad", &f.start_heading_rad);
  m.Number("start_jitter_m", &f.start_jitter_m);
  if (auto t = m.Get("topology")) {
    f.topology =
        p.Name<core::control::Topology>(*t, m.Path("topology"), core::control::TopologyFromName,
                                        "complete, ring, chain, leader_follower, custom");
  }
  if (auto a = m.Get("adjacency")) {
    const std::string ap = m.Path("adjacency");
    if (!a->IsSequence()) p.Fail(ap, "must be a list of rows (lists of numbers)");
    for (std::size_t i = 0; i < a->size(); ++i)
      f.adjacency.push_back(p.Numbers((*a)[i], Indexed(ap, i)));
  }
  const YAML::Node robots = m.Require("robots");
  const std::string rp = m.Path("robots");
  if (!robots.IsSequence()) p.Fail(rp, "must be a list of robots");
  for (std::size_t i = 0; i < robots.size(); ++i) {
    f.robots.push_back(ParseRobot(p, robots[i], Indexed(rp, i)));
  }
  m.Finish();
  return f;
}

cfg::ObstaclesConfig ParseObstacles(const Parser& p, const YAML::Node& n, const std::string& path) {
  cfg::ObstaclesConfig o;
  MapReader r(p, n, path);
  if (auto pat = r.Get("pattern")) {
    o.pattern = p.Name<cfg::ObstaclePattern>(*pat, r.Path("pattern"), cfg::ObstaclePatternFromName,
                                             "none, opposite, side, spread, random_crossing");
  }
  r.Int("count", &o.count);
  r.Number("radius_m", &o.radius_m);
  r.Number("speed_mps", &o.speed_mps);
  r.Number("spawn_distance_m", &o.spawn_distance_m);
  r.Number("lateral_spread_m", &o.lateral_spread_m);
  r.Number("jitter_m", &o.jitter_m);
  r.Number("speed_jitter", &o.speed_jitter);
  r.Number("start_delay_s", &o.start_delay_s);
  r.Finish();
  return o;
}

cfg::ScenarioConfig ParseScenario(const Parser& p, const YAML::Node& n) {
  cfg::ScenarioConfig s;
  MapReader m(p, n, "scenario");
  m.String("name", &s.name);
  m.Number("dt_s", &s.dt_s);
  m.Int("max_steps", &s.max_steps);
  if (auto a = m.Get("arena")) {
    MapReader r(p, *a, m.Path("arena"));
    r.Number("width_m", &s.arena.width_m);
    r.Number("height_m", &s.arena.height_m);
    r.Bool("walls", &s.arena.walls);
    r.Finish();
  }
  m.Number("goal_tolerance_m", &s.goal_tolerance_m);
  m.Number("near_miss_margin_m", &s.near_miss_margin_m);
  if (auto u = m.Get("unicycle")) {
    MapReader r(p, *u, m.Path("unicycle"));
    r.Number("v_max_mps", &s.unicycle.v_max_mps);
    r.Number("max_turn_rad", &s.unicycle.max_turn_rad);
    r.Finish();
  }
  if (auto c = m.Get("consensus")) {
    MapReader r(p, *c, m.Path("consensus"));
    r.Number("alpha", &s.consensus.alpha);
    r.Number("beta", &s.consensus.beta);
    r.Number("gamma", &s.consensus.gamma);
    r.Bool("normalize_by_degree", &s.consensus.normalize_by_degree);
    r.Finish();
  }
  if (auto w = m.Get("reward")) {
    MapReader r(p, *w, m.Path("reward"));
    r.Number("goal", &s.reward.goal);
    r.Number("collision", &s.reward.collision);
    r.Number("step", &s.reward.step);
    r.Finish();
  }
  if (auto a = m.Get("actions")) {
    MapReader r(p, *a, m.Path("actions"));
    r.Numbers("speed_deltas_mps", &s.actions.speed_deltas_mps);
    r.Numbers("heading_deltas_rad", &s.actions.heading_deltas_rad);
    r.Finish();
  }
  if (auto sc = m.Get("scripted")) {
    MapReader r(p, *sc, m.Path("scripted"));
    r.Number("horizon_s", &s.scripted.horizon_s);
    r.Number("margin_m", &s.scripted.margin_m);
    r.Number("safety_weight_m", &s.scripted.safety_weight_m);
    r.Finish();
  }
  const YAML::Node formations = m.Require("formations");
  const std::string fp = m.Path("formations");
  if (!formations.IsSequence()) p.Fail(fp, "must be a list of formations");
  for (std::size_t i = 0; i < formations.size(); ++i) {
    s.formations.push_back(ParseFormation(p, formations[i], Indexed(fp, i)));
  }
  if (auto o = m.Get("obstacles")) s.obstacles = ParseObstacles(p, *o, m.Path("obstacles"));
  if (auto mix = m.Get("obstacle_mix")) {
    const std::string mp = m.Path("obstacle_mix");
    if (!mix->IsSequence()) p.Fail(mp, "must be a list of obstacle blocks");
    for (std::size_t i = 0; i < mix->size(); ++i) {
      s.obstacle_mix.push_back(ParseObstacles(p, (*mix)[i], Indexed(mp, i)));
    }
  }
  if (auto b = m.Get("static_boxes")) {
    const std::string bp = m.Path("static_boxes");
    if (!b->IsSequence()) p.Fail(bp, "must be a list of boxes");
    for (std::size_t i = 0; i < b->size(); ++i) {
      cfg::StaticBoxConfig box;
      MapReader r(p, (*b)[i], Indexed(bp, i));
      r.Vec2("center_m", &box.center_m);
      r.Vec2("size_m", &box.size_m);
      r.Finish();
      s.static_boxes.push_back(box);
    }
  }
  m.Finish();
  return s;
}

cfg::LearningConfig ParseLearning(const Parser& p, const YAML::Node& n) {
  cfg::LearningConfig l;
  MapReader m(p, n, "learning");
  if (auto mode = m.Get("mode")) {
    l.mode = p.Name<cfg::LearningMode>(*mode, "learning.mode", cfg::LearningModeFromName,
                                       "sync, async");
  }
  if (auto sharing = m.Get("sharing")) {
    l.sharing = p.Name<cfg::ModelSharing>(*sharing, "learning.sharing", cfg::ModelSharingFromName,
                                          "shared, per_robot");
  }
  if (auto h = m.Get("hidden_sizes")) {
    const std::string hp = "learning.hidden_sizes";
    if (!h->IsSequence()) p.Fail(hp, "must be a list of integers");
    l.hidden_sizes.clear();
    for (std::size_t i = 0; i < h->size(); ++i) l.hidden_sizes.push_back(p.Int((*h)[i], Indexed(hp, i)));
  }
  m.Fields(cfg::LearningFields(), &l);
  m.Finish();
  return l;
}

cfg::RunConfig ParseRoot(const Parser& p, const YAML::Node& root) {
  cfg::RunConfig c;
  MapReader m(p, root, "");
  c.scenario = ParseScenario(p, m.Require("scenario"));
  if (auto r = m.Get("run")) {
    MapReader rr(p, *r, "run");
    rr.Int("episodes", &c.run.episodes);
    if (auto s = rr.Get("seed")) {
      const long long seed = p.Integer(*s, "run.seed");
      if (seed < 0) p.Fail("run.seed", "must be >= 0");
      c.run.seed = static_cast<std::uint64_t>(seed);
    }
    if (auto pol = rr.Get("policy")) {
      c.run.policy = p.Name<cfg::PolicyKind>(*pol, "run.policy", cfg::PolicyKindFromName,
                                             cfg::PolicyKindNames().data());
    }
    rr.Finish();
  }
  if (auto l = m.Get("learning")) c.learning = ParseLearning(p, *l);
  if (auto r = m.Get("runtime")) {
    MapReader rr(p, *r, "runtime");
    if (auto mode = rr.Get("mode")) {
      c.runtime.mode = p.Name<cfg::RuntimeMode>(*mode, "runtime.mode", cfg::RuntimeModeFromName,
                                                "lockstep, realtime");
    }
    rr.Number("tick_hz", &c.runtime.tick_hz);
    rr.Int("command_timeout_ms", &c.runtime.command_timeout_ms);
    rr.Int("neighbour_timeout_ms", &c.runtime.neighbour_timeout_ms);
    rr.Number("discovery_timeout_s", &c.runtime.discovery_timeout_s);
    rr.Int("test_loss_per_mille", &c.runtime.test_loss_per_mille);
    if (auto iso = rr.Get("network_isolation")) {
      c.runtime.network_isolation =
          p.Name<cfg::NetworkIsolation>(*iso, "runtime.network_isolation",
                                        cfg::NetworkIsolationFromName, "auto, required, off");
    }
    if (auto d = rr.Get("domain_id")) {
      if (d->IsScalar() && d->Scalar() == "auto") {
        c.runtime.domain_id.reset();
      } else {
        if (!d->IsScalar()) p.Fail("runtime.domain_id", "must be auto or an integer");
        try {
          c.runtime.domain_id = d->as<int>();
        } catch (const YAML::Exception&) {
          p.Fail("runtime.domain_id", "must be auto or an integer, got '" + d->Scalar() + "'");
        }
      }
    }
    rr.Finish();
  }
  if (auto sec = m.Get("security")) {
    MapReader sr(p, *sec, "security");
    sr.Bool("enabled", &c.security.enabled);
    sr.Finish();
  }
  m.Finish();
  return c;
}

// Shortest text that reads back as the same double.
std::string Num(double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

void EmitVec2(YAML::Emitter& e, const char* key, const Eigen::Vector2d& v) {
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << Num(v.x()) << Num(v.y())
    << YAML::EndSeq;
}

void EmitNumbers(YAML::Emitter& e, const std::vector<double>& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (double x : v) e << Num(x);
  e << YAML::EndSeq;
}

void EmitObstacles(YAML::Emitter& e, const cfg::ObstaclesConfig& o) {
  e << YAML::BeginMap;
  e << YAML::Key << "pattern" << YAML::Value << std::string(cfg::ObstaclePatternName(o.pattern));
  e << YAML::Key << "count" << YAML::Value << o.count;
  e << YAML::Key << "radius_m" << YAML::Value << Num(o.radius_m);
  e << YAML::Key << "speed_mps" << YAML::Value << Num(o.speed_mps);
  e << YAML::Key << "spawn_distance_m" << YAML::Value << Num(o.spawn_distance_m);
  e << YAML::Key << "lateral_spread_m" << YAML::Value << Num(o.lateral_spread_m);
  e << YAML::Key << "jitter_m" << YAML::Value << Num(o.jitter_m);
  e << YAML::Key << "speed_jitter" << YAML::Value << Num(o.speed_jitter);
  e << YAML::Key << "start_delay_s" << YAML::Value << Num(o.start_delay_s);
  e << YAML::EndMap;
}

}  // namespace

cfg::RunConfig ParseRunConfig(const std::string& yaml_text, const std::string& file) {
  const Parser parser(file);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, "", std::string("invalid YAML: ") + e.what());
  }
  if (!root.IsDefined() || root.IsNull()) throw ConfigError(file, "", "file is empty");
  cfg::RunConfig config;
  try {
    config = ParseRoot(parser, root);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, "", std::string("invalid YAML: ") + e.what());
  }
  const cfg::ConfigIssues issues = cfg::Validate(config);
  if (!issues.empty()) throw ConfigError(file, issues.front().field, issues.front().message);
  return config;
}

cfg::RunConfig LoadRunConfig(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec)) {
    throw ConfigError(path.string(), "", "cannot read file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path.string(), "", "cannot read file");
  return ParseRunConfig(text.str(), path.string());
}

std::string DumpRunConfig(const cfg::RunConfig& c) {
  const cfg::ScenarioConfig& s = c.scenario;
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "scenario" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << s.name;
  e << YAML::Key << "dt_s" << YAML::Value << Num(s.dt_s);
  e << YAML::Key << "max_steps" << YAML::Value << s.max_steps;
  e << YAML::Key << "arena" << YAML::Value << YAML::BeginMap << YAML::Key << "width_m"
    << YAML::Value << Num(s.arena.width_m) << YAML::Key << "height_m" << YAML::Value
    << Num(s.arena.height_m) << YAML::Key << "walls" << YAML::Value << s.arena.walls
    << YAML::EndMap;
  e << YAML::Key << "goal_tolerance_m" << YAML::Value << Num(s.goal_tolerance_m);
  e << YAML::Key << "near_miss_margin_m" << YAML::Value << Num(s.near_miss_margin_m);
  e << YAML::Key << "unicycle" << YAML::Value << YAML::BeginMap << YAML::Key << "v_max_mps"
    << YAML::Value << Num(s.unicycle.v_max_mps) << YAML::Key << "max_turn_rad" << YAML::Value
    << Num(s.unicycle.max_turn_rad) << YAML::EndMap;
  e << YAML::Key << "consensus" << YAML::Value << YAML::BeginMap << YAML::Key << "alpha"
    << YAML::Value << Num(s.consensus.alpha) << YAML::Key << "beta" << YAML::Value
    << Num(s.consensus.beta) << YAML::Key << "gamma" << YAML::Value << Num(s.consensus.gamma)
    << YAML::Key << "normalize_by_degree" << YAML::Value << s.consensus.normalize_by_degree
    << YAML::EndMap;
  e << YAML::Key << "reward" << YAML::Value << YAML::BeginMap << YAML::Key << "goal" << YAML::Value
    << Num(s.reward.goal) << YAML::Key << "collision" << YAML::Value << Num(s.reward.collision)
    << YAML::Key << "step" << YAML::Value << Num(s.reward.step) << YAML::EndMap;
  e << YAML::Key << "actions" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "speed_deltas_mps" << YAML::Value;
  EmitNumbers(e, s.actions.speed_deltas_mps);
  e << YAML::Key << "heading_deltas_rad" << YAML::Value;
  EmitNumbers(e, s.actions.heading_deltas_rad);
  e << YAML::EndMap;
  e << YAML::Key << "scripted" << YAML::Value << YAML::BeginMap << YAML::Key << "horizon_s"
    << YAML::Value << Num(s.scripted.horizon_s) << YAML::Key << "margin_m" << YAML::Value
    << Num(s.scripted.margin_m) << YAML::Key << "safety_weight_m" << YAML::Value
    << Num(s.scripted.safety_weight_m) << YAML::EndMap;
  e << YAML::Key << "formations" << YAML::Value << YAML::BeginSeq;
  for (const cfg::FormationConfig& f : s.formations) {
    e << YAML::BeginMap;
    EmitVec2(e, "start_m", f.start_m);
    EmitVec2(e, "goal_m", f.goal_m);
    e << YAML::Key << "start_heading_rad" << YAML::Value << Num(f.start_heading_rad);
    e << YAML::Key << "start_jitter_m" << YAML::Value << Num(f.start_jitter_m);
    e << YAML::Key << "topology" << YAML::Value
      << std::string(core::control::TopologyName(f.topology));
    if (!f.adjacency.empty()) {
      e << YAML::Key << "adjacency" << YAML::Value << YAML::BeginSeq;
      for (const std::vector<double>& row : f.adjacency) EmitNumbers(e, row);
      e << YAML::EndSeq;
    }
    e << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
    for (const cfg::RobotConfig& r : f.robots) {
      e << YAML::Flow << YAML::BeginMap;
      EmitVec2(e, "offset_m", r.offset_m);
      e << YAML::Key << "radius_m" << YAML::Value << Num(r.radius_m) << YAML::EndMap;
    }
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "obstacles" << YAML::Value;
  EmitObstacles(e, s.obstacles);
  if (!s.obstacle_mix.empty()) {
    e << YAML::Key << "obstacle_mix" << YAML::Value << YAML::BeginSeq;
    for (const cfg::ObstaclesConfig& o : s.obstacle_mix) EmitObstacles(e, o);
    e << YAML::EndSeq;
  }
  e << YAML::Key << "static_boxes" << YAML::Value << YAML::BeginSeq;
  for (const cfg::StaticBoxConfig& b : s.static_boxes) {
    e << YAML::Flow << YAML::BeginMap;
    EmitVec2(e, "center_m", b.center_m);
    EmitVec2(e, "size_m", b.size_m);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::EndMap;  // scenario

  e << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "episodes" << YAML::Value << c.run.episodes;
  e << YAML::Key << "seed" << YAML::Value << c.run.seed;
  e << YAML::Key << "policy" << YAML::Value << std::string(cfg::PolicyKindName(c.run.policy));
  e << YAML::EndMap;

  const cfg::LearningConfig& l = c.learning;
  e << YAML::Key << "learning" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "mode" << YAML::Value << std::string(cfg::LearningModeName(l.mode));
  e << YAML::Key << "sharing" << YAML::Value << std::string(cfg::ModelSharingName(l.sharing));
  e << YAML::Key << "hidden_sizes" << YAML::Value << YAML::Flow << l.hidden_sizes;
  for (const cfg::FieldSpec<cfg::LearningConfig>& f : cfg::LearningFields()) {
    e << YAML::Key << f.key << YAML::Value;
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(l.*member)>;
          if constexpr (std::is_same_v<T, double>) {
            e << Num(l.*member);
          } else {
            e << l.*member;
          }
        },
        f.member);
  }
  e << YAML::EndMap;

  e << YAML::Key << "runtime" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "mode" << YAML::Value << std::string(cfg::RuntimeModeName(c.runtime.mode));
  e << YAML::Key << "tick_hz" << YAML::Value << Num(c.runtime.tick_hz);
  e << YAML::Key << "command_timeout_ms" << YAML::Value << c.runtime.command_timeout_ms;
  e << YAML::Key << "neighbour_timeout_ms" << YAML::Value << c.runtime.neighbour_timeout_ms;
  e << YAML::Key << "discovery_timeout_s" << YAML::Value << Num(c.runtime.discovery_timeout_s);
  e << YAML::Key << "test_loss_per_mille" << YAML::Value << c.runtime.test_loss_per_mille;
  e << YAML::Key << "network_isolation" << YAML::Value
    << std::string(cfg::NetworkIsolationName(c.runtime.network_isolation));
  e << YAML::Key << "domain_id" << YAML::Value;
  if (c.runtime.domain_id) {
    e << *c.runtime.domain_id;
  } else {
    e << "auto";
  }
  e << YAML::EndMap;
  e << YAML::Key << "security" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "enabled" << YAML::Value << c.security.enabled;
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace swarm::runfiles
