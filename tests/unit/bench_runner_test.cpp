// The runner and metrics: the optimal planner's scores, L_gt, resume, shards, the output-directory rules and the
// baselines' reduced model.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "t2r/bench/methods.hpp"
#include "t2r/bench/metrics.hpp"
#include "t2r/bench/report.hpp"
#include "t2r/bench/runner.hpp"
#include "t2r/bench/suite.hpp"
#include "t2r/engine/episode/executor.hpp"
#include "t2r/llm/backend_config.hpp"
#include "t2r/llm/oracle_backend.hpp"
#include "t2r_test/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
const std::string k_root = T2R_SOURCE_DIR;

// Every directory the tests make lives under one folder that goes when the test program ends.
const t2r_test::TempDir g_scratch("bench_test");

fs::path fresh_dir(const std::string& name) {
  fs::path p = g_scratch / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

const t2r::bench::Suite& alfred20() {
  static const t2r::bench::Suite s = [] {
    auto loaded = t2r::bench::load_suite(k_root + "/tasks/suites/alfred20.json");
    REQUIRE(loaded.ok());
    return std::move(loaded.value());
  }();
  return s;
}

// A small suite over shipped tasks, written next to the shipped suites so that its relative paths resolve.
t2r::bench::Suite small_suite() {
  auto s = t2r::bench::parse_suite(k_root + "/tasks/suites/small_test.json", R"({
  "suite": "small", "domain": "../domains/kitchen.t2r", "tables": ["by-type", "per-task"],
  "variants": [
    {"id": "wl.none", "task": "../alfred20/wash_lettuce.task", "interferences": ["move_apple_into_fridge"]},
    {"id": "wl.fac", "task": "../alfred20/wash_lettuce.task", "interferences": ["open_fridge"]},
    {"id": "wl.obs", "task": "../alfred20/wash_lettuce.task", "interferences": ["make_lettuce_dirty_again"]},
    {"id": "wl.two", "task": "../alfred20/wash_lettuce.task",
     "interferences": ["open_fridge", "make_lettuce_dirty_again"], "seen": true},
    {"id": "kd.obs", "task": "../alfred20/knife_drawer.task", "interferences": ["close_drawer"]}
  ]})");
  INFO(t2r::domain::render(s.diagnostics()));
  REQUIRE(s.ok());
  return std::move(s.value());
}

t2r::bench::BenchOptions options(const fs::path& dir, std::vector<std::string> methods) {
  t2r::bench::BenchOptions o;
  o.out_dir = dir.string();
  o.methods = std::move(methods);
  o.jobs = 2;
  return o;
}

void require_same(const std::vector<t2r::bench::EpisodeRecord>& a, const std::vector<t2r::bench::EpisodeRecord>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO(a[i].key() << " vs " << b[i].key());
    CHECK(t2r::bench::same_outcome(a[i], b[i]));
  }
}

}  // namespace

TEST_CASE("strips with the full model scores SR 1 and SPL 1 on alfred20, and SPL never exceeds SR", "[bench][runner]") {
  auto dir = fresh_dir("alfred20_strips");
  auto out = t2r::bench::run_bench(alfred20(), options(dir, {"strips-full", "strips"}));
  INFO(t2r::domain::render(out.diagnostics()));
  REQUIRE(out.ok());
  CHECK(out->complete);
  REQUIRE(out->records.size() == 120);
  auto m = t2r::bench::compute_metrics(out->records, {"strips-full", "strips"});
  REQUIRE(m.methods.size() == 2);
  for (const auto& mm : m.methods) {
    INFO(mm.method);
    CHECK(mm.all.n == 60);
    CHECK(mm.all.sr() == 1.0);
    CHECK(mm.all.spl() == 1.0);
    CHECK(mm.all.er() == 1.0);
    for (const auto& [type, r] : mm.by_type) {
      INFO(type);
      CHECK(r.n == 20);
      CHECK(r.spl() <= r.sr());
    }
    // The suite's labels are what the engine finds, change by change.
    CHECK(mm.labelled_changes == 60);
    for (const auto& d : mm.disagreements)
      WARN(d.variant << ": suite " << d.suite_label << ", engine " << d.engine_label);
    CHECK(mm.classification_accuracy() == 1.0);
  }
  for (const auto& r : out->records) {
    INFO(r.key());
    CHECK(r.spl() <= (r.success ? 1.0 : 0.0));
    CHECK(r.l_gt == r.actions);
    if (r.type == "none-impactful") CHECK(r.l_gt == r.base_length);
    if (r.type == "facilitative") CHECK(r.l_gt < r.base_length);
    if (r.type == "obstructive") CHECK(r.l_gt >= r.base_length);  // the old plan breaks; the new one may be as long
  }
}

TEST_CASE("L_gt equals the optimal plan length: steps before the change plus the optimal cost after it",
          "[bench][runner]") {
  const auto& suite = alfred20();
  for (const char* id : {"wash_lettuce.obstructive", "bowl_pencil.facilitative", "heat_apple_slice.none-impactful",
                         "examine_apple.obstructive"}) {
    INFO(id);
    const auto* v = suite.find(id);
    REQUIRE(v != nullptr);
    auto p = t2r::bench::prepare_variant(suite, *v);
    REQUIRE(p.ok());
    const auto& world = (*p)->world;
    auto base = t2r::bench::optimal_length(world, world.initial_state());
    REQUIRE(base.has_value());
    t2r::bench::StripsOptions so;
    so.full_model = true;
    auto method = t2r::bench::make_strips_method(**p, so);
    auto r = t2r::engine::run_episode(world, *method, t2r::bench::episode_options(**p));
    REQUIRE(r.success);
    REQUIRE(r.changes.size() == 1);
    REQUIRE(r.changes[0].engine.cost_after.has_value());
    CHECK(r.actions == r.changes[0].at_step + *r.changes[0].engine.cost_after);
    CHECK(*r.changes[0].engine.cost_before + r.changes[0].at_step == *base);
  }
}

TEST_CASE("a resumed run gives the same results as an uninterrupted one", "[bench][runner]") {
  auto suite = small_suite();
  auto whole_dir = fresh_dir("whole");
  auto whole = t2r::bench::run_bench(suite, options(whole_dir, {"strips-full", "strips"}));
  REQUIRE(whole.ok());
  REQUIRE(whole->records.size() == 10);

  auto dir = fresh_dir("resumed");
  auto o = options(dir, {"strips-full", "strips"});
  o.stop_after = 4;
  auto part = t2r::bench::run_bench(suite, o);
  REQUIRE(part.ok());
  CHECK_FALSE(part->complete);
  CHECK(part->ran == 4);
  CHECK(t2r::bench::read_journal(dir.string()).size() == 4);
  {
    // A kill in the middle of writing leaves half a line behind.
    std::ofstream j(dir / "journal.jsonl", std::ios::app);
    j << "{\"variant\": \"wl.fac\", \"method\": \"str";
  }
  o.stop_after = 0;
  o.resume = true;
  auto rest = t2r::bench::run_bench(suite, o);
  INFO(t2r::domain::render(rest.diagnostics()));
  REQUIRE(rest.ok());
  CHECK(rest->complete);
  CHECK(rest->resumed == 4);
  CHECK(rest->ran == 6);
  require_same(rest->records, whole->records);
  // The journal holds the episodes in the order they finished; every one of them is there once.
  auto journal = t2r::bench::read_journal(dir.string());
  REQUIRE(journal.size() == whole->records.size());
  for (const auto& r : whole->records) {
    auto it = std::find_if(journal.begin(), journal.end(), [&](const auto& x) { return x.key() == r.key(); });
    REQUIRE(it != journal.end());
    CHECK(t2r::bench::same_outcome(*it, r));
  }
}

TEST_CASE("shards merge to the unsharded result", "[bench][runner]") {
  auto suite = small_suite();
  auto whole = t2r::bench::run_bench(suite, options(fresh_dir("unsharded"), {"strips-full", "strips"}));
  REQUIRE(whole.ok());
  std::vector<std::string> dirs;
  std::size_t total = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    auto d = fresh_dir("shard" + std::to_string(k));
    auto o = options(d, {"strips-full", "strips"});
    o.shard_index = k;
    o.shard_count = 3;
    auto r = t2r::bench::run_bench(suite, o);
    REQUIRE(r.ok());
    total += r->records.size();
    dirs.push_back(d.string());
  }
  CHECK(total == 10);
  auto merged = t2r::bench::merge_runs(dirs);
  REQUIRE(merged.ok());
  require_same(merged->records, whole->records);
  CHECK(merged->methods == std::vector<std::string>{"strips-full", "strips"});

  auto shard = t2r::bench::parse_shard("2/3");
  REQUIRE(shard.ok());
  CHECK(shard->first == 1);
  CHECK(shard->second == 3);
  for (const char* bad : {"0/3", "4/3", "x/3", "3", "1/0", "-1/2"}) {
    INFO(bad);
    auto b = t2r::bench::parse_shard(bad);
    REQUIRE_FALSE(b.ok());
    CHECK(b.diagnostics().items().front().code == "E266");
  }
}

TEST_CASE("a run never overwrites another run's outputs without force", "[bench][runner]") {
  auto suite = small_suite();
  auto dir = fresh_dir("guarded");
  REQUIRE(t2r::bench::run_bench(suite, options(dir, {"strips"})).ok());
  auto again = t2r::bench::run_bench(suite, options(dir, {"strips"}));
  REQUIRE_FALSE(again.ok());
  CHECK(again.diagnostics().items().front().code == "E268");
  CHECK(again.diagnostics().items().front().message.find("use --resume to continue it or --force to replace it") !=
        std::string::npos);

  auto other = options(dir, {"strips-full"});
  other.resume = true;
  auto mismatch = t2r::bench::run_bench(suite, other);
  REQUIRE_FALSE(mismatch.ok());
  CHECK(mismatch.diagnostics().items().front().code == "E269");
  CHECK(mismatch.diagnostics().items().front().message.find("methods [\"strips\"], not [\"strips-full\"]") !=
        std::string::npos);

  auto forced = options(dir, {"strips-full"});
  forced.force = true;
  auto f = t2r::bench::run_bench(suite, forced);
  REQUIRE(f.ok());
  CHECK(f->ran == 5);
  CHECK(t2r::bench::read_journal(dir.string()).size() == 5);
}

TEST_CASE("metrics: ER, SR, SPL, SSR/USR and successes per task", "[bench][metrics]") {
  using t2r::bench::EpisodeRecord;
  auto rec = [](std::string variant, std::string type, bool seen, bool success, bool exec, std::size_t l,
                std::size_t l_gt) {
    EpisodeRecord r;
    r.variant = variant;
    r.group = variant.substr(0, 1);
    r.type = type;
    r.method = "m";
    r.seen = seen;
    r.success = success;
    r.executable = exec;
    r.actions = l;
    r.l_gt = l_gt;
    return r;
  };
  std::vector<EpisodeRecord> rs = {
      rec("a1", "obstructive", true, true, true, 10, 8), rec("a2", "obstructive", false, false, false, 3, 8),
      rec("b1", "obstructive", false, true, true, 6, 6), rec("b2", "facilitative", false, true, true, 4, 5)};
  auto m = t2r::bench::compute_metrics(rs);
  REQUIRE(m.methods.size() == 1);
  const auto& o = m.methods[0].by_type.at("obstructive");
  CHECK(o.n == 3);
  CHECK(o.er() == Approx(2.0 / 3));
  CHECK(o.sr() == Approx(2.0 / 3));
  CHECK(o.spl() == Approx((0.8 + 0 + 1.0) / 3));
  CHECK(m.methods[0].by_type.at("facilitative").spl() == Approx(1.0));  // shorter than L_gt is capped at 1
  CHECK(m.methods[0].seen.sr() == 1.0);
  CHECK(m.methods[0].unseen.sr() == Approx(2.0 / 3));
  CHECK(m.methods[0].by_group.at("a").successes == 1);
  CHECK(m.methods[0].by_group.at("b").successes == 2);
}

TEST_CASE("the baselines' reduced model hides unseen objects and attributes", "[bench][methods]") {
  auto s = t2r::bench::parse_suite(k_root + "/tasks/suites/reduced_test.json", R"({
  "suite": "r", "domain": "../domains/tabletop.t2r",
  "variants": [{"id": "p1", "task": "../realworld/place1.task", "interferences": ["basket_filled"]}]})");
  INFO(t2r::domain::render(s.diagnostics()));
  REQUIRE(s.ok());
  const auto& v = s->variants[0];
  // The mangosteen is on the table from the start, so the baselines know it; only `full` is new to them.
  CHECK(v.hidden_objects.empty());
  CHECK(v.hidden_predicates == std::vector<std::string>{"full"});
  auto p = t2r::bench::prepare_variant(*s, v);
  REQUIRE(p.ok());
  CHECK((*p)->baseline_task->objects().size() == (*p)->world_task->objects().size());

  t2r::bench::ModelView view((*p)->world, (*p)->baseline, (*p)->hidden_predicates);
  auto world_state = (*p)->world.initial_state();
  // Make the basket full in the world: the baseline cannot see it.
  auto full = (*p)->world.find_atom(t2r::domain::GroundAtom{(*p)->world.domain().find_predicate("full"),
                                                            {(*p)->world_task->find_object("PinkBasket")}});
  REQUIRE(full.valid());
  world_state.set(full);
  auto seen = view.observe(world_state);
  CHECK(seen.count() == view.observe((*p)->world.initial_state()).count());

  auto full_method = t2r::bench::make_strips_method(**p, {true, 30, 3});
  auto own_method = t2r::bench::make_strips_method(**p, {});
  auto with_full = t2r::engine::run_episode((*p)->world, *full_method, t2r::bench::episode_options(**p));
  auto with_own = t2r::engine::run_episode((*p)->world, *own_method, t2r::bench::episode_options(**p));
  CHECK(with_full.success);
  CHECK_FALSE(with_own.success);
  CHECK_FALSE(with_own.executable);
  CHECK(with_own.end_reason.find("gave up: Put(Lemon, PinkBasket) failed 3 times in a row") == 0);
}

TEST_CASE("ours-no-online with the oracle scores SR 0 on obstructive and 1 on none-impactful variants",
          "[bench][runner][llm]") {
  REQUIRE(t2r::bench::find_method("ours-no-online") != nullptr);
  t2r::llm::BackendConfig config;
  config.kind = t2r::llm::BackendKind::Oracle;
  auto backend = t2r::llm::make_backend(config, t2r::llm::make_oracle_backend);
  INFO(t2r::domain::render(backend.diagnostics()));
  REQUIRE(backend.ok());
  auto o = options(fresh_dir("no_online"), {"ours-no-online"});
  o.backend = *backend;
  o.backend_label = (*backend)->describe();
  auto out = t2r::bench::run_bench(alfred20(), o);
  INFO(t2r::domain::render(out.diagnostics()));
  REQUIRE(out.ok());
  auto m = t2r::bench::compute_metrics(out->records);
  REQUIRE(m.methods.size() == 1);
  const auto& mm = m.methods[0];
  CHECK(mm.by_type.at("obstructive").n == 20);
  CHECK(mm.by_type.at("obstructive").sr() == 0.0);
  CHECK(mm.by_type.at("none-impactful").sr() == 1.0);
  CHECK(mm.by_type.at("none-impactful").spl() == 1.0);
  for (const auto& [type, r] : mm.by_type) CHECK(r.spl() <= r.sr());
}

TEST_CASE("episodes of tasks with a scene run with motion checks: after the door closes the planner opens it",
          "[bench][runner][motion]") {
  auto s = t2r::bench::parse_suite(k_root + "/tasks/suites/motion_test.json", R"({
  "suite": "m", "domain": "../domains/walkplace.t2r",
  "variants": [{"id": "door", "task": "../realworld/walk_place.task", "interferences": ["door_closed"]}]})");
  INFO(t2r::domain::render(s.diagnostics()));
  REQUIRE(s.ok());
  REQUIRE(s->variants[0].scene != nullptr);
  auto p = t2r::bench::prepare_variant(*s, s->variants[0]);
  REQUIRE(p.ok());
  // L_gt: symbolically a closed door changes nothing (7 actions); in the scene the robot must open it (9).
  auto with_motion = t2r::bench::measure_ground_truth(**p);
  REQUIRE(with_motion.solved);
  CHECK(with_motion.l_gt == 9);
  t2r::bench::MotionSettings off;
  off.enabled = false;
  CHECK(t2r::bench::measure_ground_truth(**p, off).l_gt == 7);

  auto out = t2r::bench::run_bench(*s, options(fresh_dir("motion"), {"strips-full", "strips"}));
  INFO(t2r::domain::render(out.diagnostics()));
  REQUIRE(out.ok());
  REQUIRE(out->records.size() == 2);
  for (const auto& r : out->records) {
    INFO(r.method);
    CHECK(r.success);
    CHECK(r.executable);
    CHECK(r.actions == 9);
    CHECK(r.l_gt == 9);
    CHECK(r.motion_seconds > 0);  // counted apart from planning
    REQUIRE(r.plans.size() == 2);
    const auto& replanned = r.plans[1].plan;
    CHECK(std::find(replanned.begin(), replanned.end(), "Open(Door1)") != replanned.end());
    REQUIRE(r.changes.size() == 1);
    CHECK(r.changes[0].engine_label == "obstructive");
  }

  // A step the planner did not foresee fails in the executor with the motion checker's reason.
  auto o = options(fresh_dir("motion_off"), {"strips-full"});
  o.motion.enabled = false;
  auto blind = t2r::bench::run_bench(*s, o);
  REQUIRE(blind.ok());
  CHECK(blind->records[0].actions == 7);
  CHECK(blind->records[0].motion_seconds == 0);
  CHECK(blind->records[0].changes[0].engine_label == "none-impactful");
}

TEST_CASE("LLM methods see the scene: on the oracle, Text2Reaction opens the door a passer-by closed",
          "[bench][runner][motion][llm]") {
  auto s = t2r::bench::parse_suite(k_root + "/tasks/suites/motion_llm_test.json", R"({
  "suite": "m", "domain": "../domains/walkplace.t2r",
  "variants": [{"id": "door", "task": "../realworld/walk_place.task", "interferences": ["door_closed"]}]})");
  REQUIRE(s.ok());
  t2r::llm::BackendConfig config;
  config.kind = t2r::llm::BackendKind::Oracle;
  auto backend = t2r::llm::make_backend(config, t2r::llm::make_oracle_backend);
  REQUIRE(backend.ok());
  auto o = options(fresh_dir("motion_llm"), {"text2reaction"});
  o.backend = *backend;
  o.backend_label = (*backend)->describe();
  auto out = t2r::bench::run_bench(*s, o);
  INFO(t2r::domain::render(out.diagnostics()));
  REQUIRE(out.ok());
  REQUIRE(out->records.size() == 1);
  for (const auto& r : out->records) {
    CHECK(r.success);
    CHECK(r.executable);
    CHECK(r.actions == 9);
    CHECK(r.l_gt == 9);
    REQUIRE(r.plans.size() >= 2);
    const auto& replanned = r.plans.back().plan;
    CHECK(std::find(replanned.begin(), replanned.end(), "Open(Door1)") != replanned.end());
  }
}

TEST_CASE("realworld: Table IV gives the successful rounds out of 10 per task", "[bench][runner][motion]") {
  auto loaded = t2r::bench::load_suite(k_root + "/tasks/suites/realworld.json");
  REQUIRE(loaded.ok());
  auto out = t2r::bench::run_bench(*loaded, options(fresh_dir("realworld"), {"strips-full", "strips"}));
  INFO(t2r::domain::render(out.diagnostics()));
  REQUIRE(out.ok());
  REQUIRE(out->records.size() == 80);
  auto m = t2r::bench::compute_metrics(out->records, {"strips-full", "strips"});
  const auto* full = m.find("strips-full");
  const auto* own = m.find("strips");
  REQUIRE(full != nullptr);
  REQUIRE(own != nullptr);
  for (const char* g : {"Place1", "Place2", "Place3", "Walk-Place"}) {
    INFO(g);
    CHECK(full->by_group.at(g).n == 10);
    CHECK(full->by_group.at(g).successes == 10);
    // The baseline's model lacks the unseen changes: it fails every round that has one.
    CHECK(own->by_group.at(g).successes < 10);
  }
  for (const auto& r : out->records) {
    INFO(r.key());
    if (r.method == "strips" && !r.success) CHECK(r.end_reason.find("gave up: ") == 0);
    bool unseen = false;
    for (const auto& c : r.changes) unseen = unseen || c.unseen;
    if (r.method == "strips" && !unseen) CHECK(r.success);
    CHECK(r.spl() <= (r.success ? 1.0 : 0.0));
  }
  t2r::bench::ReportOptions ro;
  ro.suite = loaded->name;
  ro.tables = loaded->tables;
  ro.methods = {"strips-full", "strips"};
  auto md = t2r::bench::render_markdown(m, out->records, ro);
  CHECK(md.find("| Method | Place1 | Place2 | Place3 | Walk-Place |") != std::string::npos);
  CHECK(md.find("| strips-full | 10/10 | 10/10 | 10/10 | 10/10 |") != std::string::npos);
}

TEST_CASE("a resumed run must give learned its policy from the same place", "[bench][runner][learned]") {
  auto s = t2r::bench::parse_suite(k_root + "/tasks/suites/resume_test.json", R"({
  "suite": "r", "domain": "../domains/kitchen.t2r",
  "variants": [{"id": "wa", "task": "../kitchen51/wash_apple.task", "interferences": ["fruit_washed"], "training": true}]})");
  REQUIRE(s.ok());
  auto dir = fresh_dir("learned_resume");
  REQUIRE(t2r::bench::run_bench(*s, options(dir, {"learned"})).ok());
  auto o = options(dir, {"learned"});
  o.resume = true;
  o.learned_model_path = "elsewhere.json";
  auto r = t2r::bench::run_bench(*s, o);
  REQUIRE_FALSE(r.ok());
  CHECK(r.diagnostics().items().front().code == "E269");
  CHECK(r.diagnostics().items().front().message.find("it was run with learned \"trained from the suite\", not "
                                                     "\"model elsewhere.json\"") != std::string::npos);
  o.learned_model_path.clear();
  auto same = t2r::bench::run_bench(*s, o);
  REQUIRE(same.ok());
  CHECK(same->resumed == 1);
  CHECK(same->ran == 0);
}
