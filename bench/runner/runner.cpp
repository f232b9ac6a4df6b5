#include "runner/runner.hpp"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>

#include "core/errors.hpp"
#include "core/fnv_hash.hpp"
#include "core/memory_budget.hpp"
#include "core/cpu_placement.hpp"
#include "core/machine_load.hpp"
#include "core/turns.hpp"
#include "geometry/mesh_source.hpp"
#include "gl/offscreen_target.hpp"
#include "render/camera.hpp"
#include "render/fidelity.hpp"
#include "report/run_files.hpp"
#include "runner/input_cache.hpp"
#include "runner/schedule.hpp"
#include "render/scene.hpp"
#include "render/step_count.hpp"
#include "render/technique_program.hpp"
#include "render/work_counts.hpp"
#include "suite/suites.hpp"
#include "suite/summary.hpp"
#include "techniques/registry.hpp"
#include "textures/image_io.hpp"
#include "textures/texture_source.hpp"
#include "core/clock.hpp"
#include "timing/frame_clock.hpp"
#include "timing/statistics.hpp"

namespace texbench {
namespace {

struct Member {
  ConfigResult result;
  const TechniqueInfo* technique = nullptr;
  TechniqueConfig config;
  std::unique_ptr<PreparedFrame> frame;
  std::unique_ptr<FrameClock> clock;
  std::vector<double> cpu_all, gpu_all;  // warm-up frames included; gpu -1 without queries
  std::vector<int> rounds;                // the timed frames' rounds
  Image final_image;                      // kept for the fidelity measure
  int block = 4;                          // frames per block, from the settings and its warm-up
};

void prepare(Member& m, Context& context, const GlCapabilities& caps, const TechniqueCatalog& catalog,
             InputCache& cache, const RunSettings& s) {
  ConfigResult& r = m.result;
  r.width = s.width;
  r.height = s.height;
  try {
    m.technique = &catalog.find(r.spec.technique);
    m.config = resolveTechnique(*m.technique, r.spec.request);
    r.form = std::string(formName(m.config.form));
    r.linear_steps = m.config.linear_steps;
    r.binary_steps = m.config.binary_steps;
    r.shadow = m.config.shadow;
    // prepareFrame checks this too; asking first spares a skipped config its inputs (a cone map
    // costs seconds).
    if (const std::string why = unsupportedReason(*m.technique, caps); !why.empty())
      throw EnvironmentError(why);
    const LoadedMesh& mesh = cache.mesh(r.spec);
    r.tessellation = mesh.tess;
    r.triangles = mesh.mesh.triangleCount();
    r.vertices = mesh.mesh.vertices.size();
    const float scale = static_cast<float>(m.config.heightScale());
    m.frame = std::make_unique<PreparedFrame>(prepareFrame(context, caps, *m.technique, m.config, mesh.mesh,
                                                           cache.sceneMaps(r.spec, m.technique->maps, scale),
                                                           r.spec.view, s.width, s.height));
    r.compile_ms = m.frame->built.build_ms;
    r.program_bytes = m.frame->built.program_bytes;
    m.clock = std::make_unique<FrameClock>(s.gpu_queries);
  } catch (const EnvironmentError& e) {
    r.status = Status::skipped;
    r.error = oneLine(e.what());
  } catch (const std::exception& e) {
    r.status = Status::failed;
    r.error = oneLine(e.what());
  }
}

void frame(Member& m, int round = -1) {
  const FrameTime t = m.clock->time([&] { drawFrame(m.frame->built, m.frame->scene); });
  m.cpu_all.push_back(t.cpu_ms);
  m.gpu_all.push_back(t.gpu_ms);
  if (round >= 0) m.rounds.push_back(round);
}

// Frames until the last warmup_window are stable (split halves within 5%), at least 3 (2 with
// a window of 2), at most 60 or warmup_max_s; then the member's block length (block_ms) from
// its last warm frames.
void warmUp(Member& m, const RunSettings& s, const RunHooks& hooks) {
  const auto start = Clock::now();
  while (!hooks.stopRequested()) {
    frame(m);
    const std::size_t n = m.cpu_all.size();
    const auto least = static_cast<std::size_t>(std::min(3, s.warmup_window));
    if (n >= least && (splitHalfStable(m.cpu_all, s.warmup_window, 0.05) || n >= 60 || secondsSince(start) > s.warmup_max_s))
      break;
  }
  m.result.warmup_frames = static_cast<int>(m.cpu_all.size());
  m.block = s.block_frames;
  if (s.block_ms > 0 && !m.cpu_all.empty()) {
    // Expensive frames get blocks of one, so that a short launch still has rounds to pair;
    // cheap ones keep several, so that most of a block's frames follow a warm one, not the
    // other side's turn.
    const std::size_t k = std::min<std::size_t>(4, m.cpu_all.size());
    const double ms = median(std::span<const double>(m.cpu_all).last(k));
    // Run-wide, a block lasts block_ms at least (a 15 ms config draws two frames, not one): the
    // run's length is rounds of every config, and rounds come from each config's own time.
    const double frames = s.block_at_least ? std::ceil(s.block_ms / std::max(ms, 1e-3)) : std::round(s.block_ms / std::max(ms, 1e-3));
    m.block = std::clamp(static_cast<int>(frames), 1, s.block_frames);
  }
}

std::span<const double> timedFrames(const Member& m) {
  return {m.cpu_all.data() + m.result.warmup_frames,
          m.cpu_all.size() - static_cast<std::size_t>(m.result.warmup_frames)};
}

// The relative half-width of the median's 95% order-statistic interval (O(n): cheap enough to
// check while sampling); infinite below ten values.
double relativeHalfWidth(std::span<const double> x) {
  if (x.size() < 10) return std::numeric_limits<double>::infinity();
  const Interval ci = medianCiOrderStatistics(x);
  const double med = median(x);
  return med > 0 ? (ci.high - ci.low) / 2.0 / med : std::numeric_limits<double>::infinity();
}

// Precise enough: every member's median within the target, and in a paired group every ratio to
// the first member too, judged as it is reported: the median of the per-round ratios.
bool precise(const std::vector<Member*>& members, double target) {
  const Member& base = *members.front();
  for (const Member* m : members) {
    if (relativeHalfWidth(timedFrames(*m)) > target) return false;
    if (m == &base) continue;
    const std::vector<double> r = pairedBlockRatios(timedFrames(base), base.rounds, timedFrames(*m), m->rounds);
    if (relativeHalfWidth(r) > target) return false;
  }
  return true;
}

// One turn of a child of `texbench ab` for as long as it lives (nothing without turns): taken
// on construction, given back on destruction, exceptions included.
// `waited`, when given, adds the time spent waiting for the turn: the other side's, not ours.
// `ends_unit`: the unit's last turn, after which the parent holds this side until the other
// has ended the unit too (core/turns.hpp).
class Turn {
 public:
  explicit Turn(const RunHooks& hooks, double* waited = nullptr, bool ends_unit = false)
      : turns_(hooks.turns), ends_unit_(ends_unit) {
    if (!turns_) return;
    const auto start = Clock::now();
    turns_->take();
    if (waited) *waited += secondsSince(start);
  }
  ~Turn() {
    try {
      if (turns_) turns_->give(ends_unit_);
    } catch (const std::exception&) {
      // The parent has gone; the next take() says so.
    }
  }
  Turn(const Turn&) = delete;
  Turn& operator=(const Turn&) = delete;

 private:
  TurnClient* turns_;
  bool ends_unit_;
};

void warmUpAll(std::vector<Member*>& members, const RunSettings& s, const RunHooks& hooks, RunTotals& totals) {
  const auto warm_start = Clock::now();
  for (Member* m : members) {
    m->frame->scene.bindTextures();
    warmUp(*m, s, hooks);
  }
  totals.warmup_s += secondsSince(warm_start);
}

// A round is measured again when the drawing thread was off its CPU for more than this share
// of the round's frames (wall time less the thread's own CPU time): another process took the
// CPU for a while (on a shared runner the scheduler moves a busy neighbour onto a pinned run's
// CPU now and then). Quiet rounds here lose 0.1 to 0.5% to interrupts and the kernel's own work.
constexpr double kDisturbedShare = 0.02;

// Where the driver rasterises in the thread that calls it (softpipe; llvmpipe with no worker
// threads, as --cpus auto sets it beside a busy core), the thread's own CPU time is the frame's
// work, and the wall time beyond it is time another process had. Elsewhere (worker threads, a
// real GPU) the thread waits by design, and rounds are not watched.
bool drawsInCallingThread(const GlCapabilities& caps) {
  if (caps.renderer.find("softpipe") != std::string::npos) return true;
  const char* threads = std::getenv("LP_NUM_THREADS");
  return caps.renderer.find("llvmpipe") != std::string::npos && threads && std::string(threads) == "0";
}

// One round's frames, timed twice: wall and the drawing thread's CPU.
class RoundWatch {
 public:
  explicit RoundWatch(bool on) : on_(on) {}
  void blockStarts() {
    if (!on_) return;
    wall_start_ = Clock::now();
    cpu_start_ = threadCpuSeconds();
  }
  void blockEnds() {
    if (!on_) return;
    wall_s_ += secondsSince(wall_start_);
    cpu_s_ += threadCpuSeconds() - cpu_start_;
  }
  // Whether the round just ended was disturbed; starts the next round.
  bool roundDisturbed() {
    const bool disturbed = on_ && wall_s_ > 0 && (wall_s_ - cpu_s_) > kDisturbedShare * wall_s_;
    wall_s_ = cpu_s_ = 0;
    return disturbed;
  }

 private:
  bool on_;
  Clock::time_point wall_start_{};
  double cpu_start_ = 0, wall_s_ = 0, cpu_s_ = 0;
};

// Takes a disturbed round's frames back out of every member (they are the last ones pushed):
// the round is measured again by the rounds that follow. Never more rounds dropped than kept
// (three at the start): a CPU taken for good is the machine's state, not a burst, and the run
// then keeps what it measures and reports the load (other_cpu_own) instead of starving.
bool dropRound(std::vector<Member*>& members, int round, int kept, int& dropped, RunTotals& totals) {
  if (dropped + 1 > std::max(3, kept)) return false;
  ++dropped;
  for (Member* m : members) {
    while (!m->rounds.empty() && m->rounds.back() == round) {
      totals.frame_s += m->cpu_all.back() / 1000.0;  // drawn, so the harness's figures count them
      ++totals.frames;
      m->cpu_all.pop_back();
      m->gpu_all.pop_back();
      m->rounds.pop_back();
    }
  }
  return true;
}

// What stops together: a paired group's members (their ratios are judged together), or a lone
// config. Its sampling time counts its own blocks only.
struct SamplingSet {
  std::vector<Member*> members;
  double sampled_s = 0;
  bool satisfied = false;  // precise enough, or at --max-time: it may stop
  bool done = false;       // stopped: its members' results hold their frames
};

// The blocks of one round-robin: sets sampling side by side, every round every member of every
// set still sampling drawing one block, in a fresh seeded order; a set stops by its own
// precision, or at the time limits, after at least `least_rounds` kept rounds. Rounds are
// numbered from `first_round`, so that rounds of different round-robins never share a number.
struct RoundRobin {
  std::vector<SamplingSet*> sets;
  std::uint64_t seed = 1;
  int first_round = 0;
  int chunk = 0;
  int least_rounds = 1;
  // Every set samples until every set may stop (the run-wide interleave); false: each set stops
  // by itself.
  bool together = false;
  std::function<void(const SamplingSet&)> satisfied;  // together: as each set may stop (progress)
  int warm_rounds = 0;  // untimed rounds before the first kept one
  double block_ms = 0;  // with warm rounds: each member's block set again to last this long
  int block_frames = 1;
  int max_rounds = 0;   // > 0: a set may stop after this many kept rounds whatever its time
};

// A member's frames handed to its result once it has stopped sampling: the timed ones (warm-up
// left out) with their rounds, and the machine's load while they were drawn.
void collect(Member& m, const MachineLoad& machine, RunTotals& totals) {
  m.result.load_avg = machine.load_avg;
  m.result.other_cpu = machine.other_cpu;
  m.result.other_cpu_own = machine.other_cpu_own;
  for (double ms : m.cpu_all) totals.frame_s += ms / 1000.0;
  totals.frames += m.cpu_all.size();
  const auto w = static_cast<std::ptrdiff_t>(m.result.warmup_frames);
  m.result.cpu_ms.assign(m.cpu_all.begin() + w, m.cpu_all.end());
  m.result.gpu_ms.assign(m.gpu_all.begin() + w, m.gpu_all.end());
  m.result.round = m.rounds;
}

// `set_done` is called as each set stops sampling (its members' results hold their frames by
// then), between rounds, so that its unit can be finished and reported while others sample on.
void measure(RoundRobin& rr, const RunSettings& s, bool watch_rounds, const RunHooks& hooks, RunTotals& totals,
             const std::function<void(const SamplingSet&)>& set_done, int& next_round) {
  SplitMix64 rng(rr.seed);
  double last_check = 0;
  // The time this process spent sampling, its own overhead included: with turns, the other
  // side's turns are not ours.
  const auto start = Clock::now();
  double waited = 0, elapsed = 0;
  // The machine's load over the frames: the whole loop alone; with turns, our turns only (the
  // other side is meant to run between them).
  LoadMeter load(allowedCpus());
  RoundWatch watch(watch_rounds);
  int kept = 0, dropped = 0, disturbed = 0;
  std::vector<Member*> order, active;  // order: the last round's
  // Warm rounds: the round-robin itself, untimed, so that every member has drawn beside the
  // others before its first kept frame (a block costs what its neighbours leave in the caches,
  // which a member's warm-up alone does not show). Their frames count as warm-up.
  for (SamplingSet* set : rr.sets) order.insert(order.end(), set->members.begin(), set->members.end());
  for (int w = 0; w < rr.warm_rounds && !hooks.stopRequested(); ++w) {
    shuffleRound(std::span<Member*>(order), rng);
    for (Member* m : order) {
      const Turn turn(hooks, &waited);
      for (int b = 0; b < m->block && !hooks.stopRequested(); ++b) frame(*m);
    }
  }
  if (rr.warm_rounds > 0) {
    for (Member* m : order) {
      // The block again, from the last warm round's frames: beside the others a frame costs
      // more than alone (texture on the quick suite's plane: 3.5 ms in its warm-up, 4.8 ms in
      // the rounds), and the blocks' length is the run's length.
      const auto k = static_cast<std::size_t>(std::min<std::size_t>(static_cast<std::size_t>(m->block), m->cpu_all.size()));
      if (k > 0 && rr.block_ms > 0) {
        const double ms = median(std::span<const double>(m->cpu_all).last(k));
        m->block = std::clamp(static_cast<int>(std::ceil(rr.block_ms / std::max(ms, 1e-3))), 1, rr.block_frames);
      }
      m->result.warmup_frames = static_cast<int>(m->cpu_all.size());
    }
  }
  if (!hooks.turns) load.begin();
  int round = rr.first_round;
  for (; !hooks.stopRequested(); ++round) {
    active.clear();
    for (SamplingSet* set : rr.sets)
      if (!set->done) active.insert(active.end(), set->members.begin(), set->members.end());
    if (active.empty()) break;
    if (hooks.log && rr.together)
      hooks.log->rounds.push_back({round, rr.chunk, static_cast<int>(active.size()), secondsSince(start)});
    // A fresh seeded order every round (the same on both sides of texbench ab, which share the
    // seed, so their turns line up block for block): the last round's order shuffled again, as
    // a group's rounds always were, so a base executable from before the run-wide rounds draws
    // in the same order; a set that stopped starts it afresh from the members still sampling.
    if (order.size() != active.size()) order = active;
    shuffleRound(std::span<Member*>(order), rng);
    std::map<const Member*, double> block_s;
    for (Member* m : order) {
      const Turn turn(hooks, &waited);  // with turns, every member's block is one
      if (hooks.turns) load.begin();
      watch.blockStarts();
      const auto block_start = Clock::now();
      for (int b = 0; b < m->block && !hooks.stopRequested(); ++b) frame(*m, round);
      block_s[m] = secondsSince(block_start);
      watch.blockEnds();
      if (hooks.turns) load.end();
    }
    const bool taken = watch.roundDisturbed();
    disturbed += taken ? 1 : 0;
    const bool drop = taken && s.remeasure_disturbed && dropRound(active, round, kept, dropped, totals);
    if (drop) {
      if (hooks.log && rr.together) hooks.log->rounds.pop_back();  // measured again: not in the files
    } else {
      ++kept;
      for (SamplingSet* set : rr.sets)
        if (!set->done)
          for (const Member* m : set->members) set->sampled_s += block_s[m];
    }
    elapsed = secondsSince(start) - waited;
    // Neither time limit ends sampling before a round is kept: a short --max-time whose first
    // rounds were all disturbed (and dropped) would otherwise report a config with no frames.
    if (kept < std::max(1, rr.least_rounds)) continue;
    // The stopping rule costs O(n) per member: checked a few times a second, not every round.
    const bool due = elapsed - last_check > 0.2;
    bool checked = false;
    for (SamplingSet* set : rr.sets) {
      if (set->done || set->satisfied) continue;
      const double n = static_cast<double>(set->members.size());
      // One set alone keeps the loop's time (overhead included) as before the run-wide rounds.
      const double t = rr.sets.size() == 1 ? elapsed : set->sampled_s;
      // Together, --max-time is also a number of rounds (at blocks of block_ms): a block set
      // short by a slow warm frame would otherwise hold every set for rounds on end.
      bool stop = t >= s.max_time_s * n || (rr.max_rounds > 0 && kept >= rr.max_rounds);
      if (!stop && due && t >= s.min_time_s * n) {
        checked = true;
        stop = precise(set->members, s.target_ci);
      }
      set->satisfied = stop;
      if (stop && rr.together && rr.satisfied) rr.satisfied(*set);
    }
    if (checked) last_check = elapsed;
    // Together: nobody stops until everybody may, so that every round holds the same configs
    // (a config's block costs what its neighbours leave in the caches: docs/timing.md).
    const bool all = std::all_of(rr.sets.begin(), rr.sets.end(), [](const SamplingSet* x) { return x->done || x->satisfied; });
    if (rr.together && !all) continue;
    for (SamplingSet* set : rr.sets) {
      if (set->done || !set->satisfied) continue;
      set->done = true;
      // The load so far (with turns, the meter only runs inside our blocks anyway).
      if (!hooks.turns) load.end();
      const MachineLoad machine = load.result();
      if (!hooks.turns) load.begin();
      for (Member* m : set->members) {
        m->result.rounds_dropped = dropped;
        m->result.rounds_disturbed = watch_rounds ? disturbed : -1;
        collect(*m, machine, totals);
      }
      if (set_done) set_done(*set);
    }
  }
  next_round = round + 1;
  if (!hooks.turns) load.end();
  totals.measure_s += elapsed;
  const MachineLoad machine = load.result();
  for (SamplingSet* set : rr.sets) {
    if (set->done) continue;
    // Stopped by a signal: a set already precise enough is finished (set_done reports it); the
    // others keep their counts so far and are not reported.
    if (set->satisfied) set->done = true;
    for (Member* m : set->members) {
      m->result.rounds_disturbed = watch_rounds ? disturbed : -1;
      m->result.rounds_dropped = dropped;
      collect(*m, machine, totals);
    }
    if (set->done && set_done) set_done(*set);
  }
}

std::string hashImage(const Image& img) {
  Fnv1a h;
  for (std::uint8_t b : img.rgba) h.addByte(b);
  return h.hex();
}

void finalFrames(std::vector<Member*>& members, const OffscreenTarget& target, const RunSettings& s) {
  for (Member* m : members) {
    drawFrame(m->frame->built, m->frame->scene);
    const Image img = target.read();
    m->result.image_hash = hashImage(img);
    if (s.save_images) writeImage(img, s.image_dir + "/" + imageFileName(m->result.spec.name));
    if (s.fidelity) m->final_image = img;
  }
}

// After the group's final frames: the reference draws into its own target, so the run's target
// is bound again by the next group before it draws.
void fidelity(std::vector<Member*>& members, Context& context, const GlCapabilities& caps, InputCache& cache,
              const RunSettings& s) {
  for (Member* m : members) {
    if (!m->technique->height_field || !fidelityMeasures(parseMeshSpec(m->result.spec.mesh))) continue;
    const double scale = m->config.heightScale();
    const Fidelity f = measureFidelity(m->final_image, cache.reference(context, caps, m->result.spec, scale, s));
    m->result.has_fidelity = true;
    m->result.psnr_db = f.psnr_db;
    m->result.ssim = f.ssim;
    m->final_image = {};
  }
}

// Untimed frames after the final ones, never among the timed: one under queries for the work
// (fragments, vertices), and with --count-steps one of each march's counting variant.
void statisticsFrames(std::vector<Member*>& members, const OffscreenTarget& target, const GlCapabilities& caps,
                      const RunSettings& s) {
  for (Member* m : members) {
    target.bind();  // the fidelity reference and the previous counting frame drew into their own
    ConfigResult& r = m->result;
    const WorkCounts w = countWork(caps, m->frame->built, m->frame->scene);
    r.work_source = w.source;
    r.fragments = w.fragments;
    r.vertices_shaded = w.vertices_shaded;
    r.tess_evaluations = w.tess_evaluations;
    r.samples_passed = w.samples_passed;
    if (!s.count_steps || !m->technique->steps.linear) continue;
    r.steps_budget = stepsBudget(m->config, m->technique->steps.binary);
    if (r.samples_passed == 0) continue;  // nothing on screen: no pixel to count over
    const StepsTaken c = summariseStepCounts(drawStepCounts(caps, *m->technique, m->config, m->frame->scene,
                                                            makeView(r.spec.view, s.width, s.height), s.width,
                                                            s.height));
    r.has_steps = true;
    r.steps_linear_mean = c.linear_mean;
    r.steps_linear_p95 = c.linear_p95;
    r.steps_binary_mean = c.binary_mean;
    r.steps_shadow_mean = c.shadow_mean;
  }
  target.bind();
}

}  // namespace

std::string_view gpuQueryModeName(GpuQueryMode mode) {
  switch (mode) {
    case GpuQueryMode::on: return "on";
    case GpuQueryMode::off: return "off";
    case GpuQueryMode::automatic: break;
  }
  return "auto";
}

GpuQueryMode parseGpuQueryMode(std::string_view text) {
  for (const GpuQueryMode m : {GpuQueryMode::automatic, GpuQueryMode::on, GpuQueryMode::off})
    if (gpuQueryModeName(m) == text) return m;
  throw UsageError("--gpu-queries '" + std::string(text) + "': use auto, on or off");
}

std::string_view interleaveName(Interleave mode) {
  switch (mode) {
    case Interleave::group: return "group";
    case Interleave::none: return "none";
    case Interleave::run: break;
  }
  return "run";
}

Interleave parseInterleave(std::string_view text) {
  for (const Interleave m : {Interleave::run, Interleave::group, Interleave::none})
    if (interleaveName(m) == text) return m;
  throw UsageError("--interleave '" + std::string(text) + "': use run, group or none");
}

namespace {

// A measurement unit (a paired group or a lone config) from preparation to its results.
struct Unit {
  std::vector<std::size_t> configs;  // indices into the selection
  std::vector<Member> members;
  std::vector<Member*> runnable;
  std::vector<SamplingSet> sets;  // one (the unit), or one a member with --interleave none
  std::uint64_t bytes = 0;
  bool reported = false;
};

// What one config's prepared inputs hold on the GPU side: its vertex and index buffers and the
// maps its technique samples (with mipmaps: a third more). Programs and the target are small
// beside them and not counted. 0 where the inputs cannot be loaded (prepare says why).
std::uint64_t preparedBytes(const ConfigSpec& spec, const TechniqueCatalog& catalog, InputCache& cache) {
  try {
    const TechniqueInfo& t = catalog.find(spec.technique);
    const MeshData& mesh = cache.mesh(spec).mesh;
    std::uint64_t bytes = mesh.vertices.size() * sizeof(Vertex) + mesh.indices.size() * sizeof(std::uint32_t);
    const TechniqueConfig c = resolveTechnique(t, spec.request);
    const SceneMaps& maps = cache.sceneMaps(spec, t.maps, static_cast<float>(c.heightScale()));
    const auto image = [](std::uint64_t texels, std::uint64_t bytes_per) { return texels * bytes_per * 4 / 3; };
    bytes += image(maps.albedo.rgba.size() / 4, 4) + image(maps.normal.rgba.size() / 4, 4);
    bytes += image(maps.height.data.size(), 4) + image(maps.emboss.data.size(), 4) + image(maps.cone.data.size(), 4);
    return bytes;
  } catch (const std::exception&) {
    return 0;
  }
}

class RunMeasurer {
 public:
  RunMeasurer(Context& context, const GlCapabilities& caps, const TechniqueCatalog& catalog,
              const std::vector<ConfigSpec>& configs, const RunSettings& s, const RunHooks& hooks)
      : context_(context), caps_(caps), catalog_(catalog), configs_(configs), s_(s), hooks_(hooks),
        target_({s.width, s.height, 0}, caps), watch_rounds_(drawsInCallingThread(caps)) {
    cache_.cone_cache_dir = s.input_cache_dir;
  }

  RunTotals run() {
    std::vector<std::vector<std::size_t>> units = measurementUnits(configs_);
    // Run-wide: the chunks are planned from every unit's inputs before any is uploaded (the CPU
    // side is built once per process anyway, in the cache); otherwise a unit is a chunk.
    std::vector<std::vector<std::size_t>> plan;
    std::vector<std::uint64_t> bytes(units.size(), 0);
    if (s_.interleave == Interleave::run) {
      const auto setup_start = Clock::now();
      for (std::size_t u = 0; u < units.size(); ++u)
        for (std::size_t i : units[u]) bytes[u] += preparedBytes(configs_[i], catalog_, cache_);
      totals_.setup_s += secondsSince(setup_start);
      plan = planChunks(bytes, s_.memory_budget_bytes);
    } else {
      for (std::size_t u = 0; u < units.size(); ++u) plan.push_back({u});
    }
    for (std::size_t k = 0; k < plan.size() && !hooks_.stopRequested(); ++k) {
      std::vector<std::unique_ptr<Unit>> chunk;
      std::uint64_t chunk_bytes = 0;
      for (std::size_t u : plan[k]) {
        if (hooks_.stopRequested()) break;
        auto unit = std::make_unique<Unit>();
        unit->configs = units[u];
        unit->bytes = bytes[u];
        if (hooks_.progress && chunk.empty()) hooks_.progress(done_, configs_.size(), configs_[unit->configs.front()].name);
        prepareUnit(*unit);
        chunk_bytes += unit->bytes;
        chunk.push_back(std::move(unit));
      }
      if (!chunk.empty()) measureChunk(chunk, chunk_bytes, static_cast<int>(k));
    }
    if (hooks_.progress) hooks_.progress(done_, configs_.size(), "");
    return totals_;
  }

 private:
  void prepareUnit(Unit& u) {
    if (!setup_turn_) setup_turn_.emplace(hooks_);  // a chunk's setup and warm-up: one turn
    const auto setup_start = Clock::now();
    u.members.resize(u.configs.size());
    for (std::size_t k = 0; k < u.configs.size(); ++k) {
      u.members[k].result.spec = configs_[u.configs[k]];
      u.members[k].result.timing_source = std::string(timingSourceName(s_.source));
      prepare(u.members[k], context_, caps_, catalog_, cache_, s_);
      if (u.members[k].result.status == Status::ok) u.runnable.push_back(&u.members[k]);
    }
    totals_.setup_s += secondsSince(setup_start);
  }

  // Warm-up of every member, then the round-robin; each unit is finished (final and statistics
  // frames, results) as soon as it stops sampling, and its GL objects released with it. A chunk
  // is measured whole before the next is prepared.
  void measureChunk(std::vector<std::unique_ptr<Unit>>& chunk, std::uint64_t bytes, int index) {
    std::vector<Member*> all;
    for (auto& u : chunk) all.insert(all.end(), u->runnable.begin(), u->runnable.end());
    const bool run_wide = s_.interleave == Interleave::run;
    if (run_wide && hooks_.log) hooks_.log->chunks.push_back({static_cast<int>(all.size()), bytes, 0});
    if (run_wide && index == 1 && hooks_.note)  // said once, when the second chunk starts
      hooks_.note("the run's prepared inputs exceed --memory-budget " + formatBytes(s_.memory_budget_bytes) +
                  ": its configs are interleaved in chunks that fit (rel_cost across chunks carries the machine's "
                  "drift between them; meta.json interleave.chunks)");
    const int rounds_before = next_round_;
    if (!all.empty()) {
      target_.bind();
      try {
        // Blocks of about block_ms_run in a run-wide round-robin, so that each config gets about
        // the same time a round; a group alone keeps its short blocks of block_frames.
        RunSettings warm = s_;
        if (run_wide && s_.block_ms <= 0) {
          warm.block_ms = s_.block_ms_run;
          warm.block_frames = s_.block_frames_run;
          warm.block_at_least = true;
        }
        // Run-wide, a member's own warm-up only needs to reach warm frames (the shader's first
        // use) and its block length; the warm rounds that follow warm it beside the others.
        if (run_wide) {
          warm.warmup_window = std::min(warm.warmup_window, 2);
          warm.warmup_max_s = std::min(warm.warmup_max_s, 0.5);
        }
        warmUpAll(all, warm, hooks_, totals_);
        setup_turn_.reset();
        sample(chunk, index);
      } catch (const std::exception& e) {
        setup_turn_.reset();
        for (auto& u : chunk)
          if (!u->reported) failUnit(*u, e.what());
      }
    }
    setup_turn_.reset();
    if (run_wide && hooks_.log && !hooks_.log->chunks.empty())
      hooks_.log->chunks.back().rounds = next_round_ - rounds_before;
    // Units that never sampled (nothing runnable) are reported as they are; an interrupted unit
    // is not reported half-measured.
    for (auto& u : chunk)
      if (!u->reported && (u->runnable.empty() || !hooks_.stopRequested())) report(*u);
  }

  // The unit's final frames (hash, saved image, fidelity) and its untimed statistics frames,
  // then its results; a GL error fails the unit's configs, not the run.
  void finishUnit(Unit& u) {
    try {
      const Turn final_turn(hooks_);
      const auto final_start = Clock::now();
      finalFrames(u.runnable, target_, s_);
      if (s_.fidelity) fidelity(u.runnable, context_, caps_, cache_, s_);
      const auto statistics_start = Clock::now();
      if (s_.statistics_frames) statisticsFrames(u.runnable, target_, caps_, s_);
      totals_.statistics_s += secondsSince(statistics_start);
      totals_.final_s += secondsSince(final_start);
      context_.check("measuring " + configs_[u.configs.front()].name);
      target_.bind();
    } catch (const std::exception& e) {
      failUnit(u, e.what());
      return;
    }
    for (Member* m : u.runnable) summarise(m->result, s_.seed);
    report(u);
  }

  void failUnit(Unit& u, const std::string& why) {
    for (Member* m : u.runnable) {
      m->result.status = Status::failed;
      m->result.error = oneLine(why);
    }
    report(u);
  }

  void report(Unit& u) {
    std::vector<ConfigResult> results;
    for (Member& m : u.members) results.push_back(std::move(m.result));
    pairRatios(results, s_.seed);
    done_ += results.size();
    u.reported = true;
    for (Member& m : u.members) {  // its GL objects go now, not with the chunk
      m.frame.reset();
      m.clock.reset();
      m.cpu_all = {};
      m.gpu_all = {};
    }
    // Written in a turn of its own, which ends the unit: with several units a launch, the
    // sides start the next one together.
    const Turn unit_end(hooks_, nullptr, true);
    if (hooks_.group_done) hooks_.group_done(results);
  }

  void sample(std::vector<std::unique_ptr<Unit>>& chunk, int index) {
    std::vector<SamplingSet*> sets;
    std::map<const SamplingSet*, Unit*> unit_of;
    for (auto& u : chunk) {
      if (u->runnable.empty()) continue;
      if (s_.interleave == Interleave::none) {
        for (Member* m : u->runnable) u->sets.push_back({{m}});
      } else {
        u->sets.push_back({u->runnable});
      }
    }
    for (auto& u : chunk)
      for (SamplingSet& set : u->sets) {
        sets.push_back(&set);
        unit_of[&set] = u.get();
      }
    const auto set_done = [&](const SamplingSet& set) {
      Unit& u = *unit_of.at(&set);
      if (unitFinished(u)) finishUnit(u);
    };
    std::size_t satisfied = 0;
    const auto progress = [&](const SamplingSet& set) {
      satisfied += set.members.size();
      if (hooks_.progress) hooks_.progress(done_ + satisfied, configs_.size(), set.members.front()->result.spec.name);
    };
    if (s_.interleave == Interleave::run) {
      RoundRobin rr{sets, s_.seed ^ (0x5851F42D4C957F2Dull * static_cast<std::uint64_t>(index + 1)), next_round_,
                    index, std::max(s_.min_rounds, s_.min_rounds_run), true, progress, s_.warm_rounds_run,
                    s_.block_ms > 0 ? s_.block_ms : s_.block_ms_run, s_.block_ms > 0 ? s_.block_frames : s_.block_frames_run};
      rr.max_rounds = std::max(rr.least_rounds, static_cast<int>(std::ceil(s_.max_time_s * 1000 / rr.block_ms)));
      measure(rr, s_, watch_rounds_, hooks_, totals_, set_done, next_round_);
      return;
    }
    // One round-robin a set. A group's rounds are numbered from 0 as before the run-wide
    // rounds (both sides of texbench ab pair their blocks by these numbers); a config measured
    // alone (none) numbers on from the last, so that no two configs share a round's number.
    for (SamplingSet* set : sets) {
      if (hooks_.stopRequested()) break;
      const int group = set->members.front()->result.spec.group;
      const bool alone = s_.interleave == Interleave::none;
      RoundRobin rr{{set}, s_.seed ^ (0x9E37u * static_cast<std::uint64_t>(group + 2)), alone ? next_round_ : 0, index,
                    s_.min_rounds};
      if (alone) rr.seed ^= 0xA24BAED4963EE407ull * static_cast<std::uint64_t>(set->members.front()->result.spec.index + 2);
      int next = 0;
      measure(rr, s_, watch_rounds_, hooks_, totals_, set_done, next);
      if (alone) next_round_ = next;
    }
  }

  static bool unitFinished(const Unit& u) {
    return std::all_of(u.sets.begin(), u.sets.end(), [](const SamplingSet& set) { return set.done; });
  }

  Context& context_;
  const GlCapabilities& caps_;
  const TechniqueCatalog& catalog_;
  const std::vector<ConfigSpec>& configs_;
  const RunSettings& s_;
  const RunHooks& hooks_;
  InputCache cache_;
  const OffscreenTarget target_;
  const bool watch_rounds_;
  RunTotals totals_;
  std::optional<Turn> setup_turn_;
  std::size_t done_ = 0;
  int next_round_ = 0;  // the run-wide round-robins number their rounds on from here
};

}  // namespace

RunTotals runConfigs(Context& context, const GlCapabilities& caps, const TechniqueCatalog& catalog,
                     const std::vector<ConfigSpec>& configs, const RunSettings& s, const RunHooks& hooks) {
  return RunMeasurer(context, caps, catalog, configs, s, hooks).run();
}

}  // namespace texbench
