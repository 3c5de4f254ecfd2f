// The mutation fuzzer of issue 17's acceptance (docs/RELIABILITY.md): mutants of the example
// scenes (scenes/*.json) -- deleted keys, changed types, extreme numbers, NaN as a string,
// duplicated array items, deep nesting, long strings, truncated text -- made with a fixed seed,
// each loaded in-process and, if it loads, rendered 16x16 at 1 spp with an integrator the seed
// picks. Every mutant must either be refused with an InputError or give an image (and AOV
// layers) whose every value is finite, within 10 s, and throw nothing else. A crash ends the
// executable (ctest reports it).
//
// Before mutating, each scene is made cheap to render (16x16, 1 spp, few photons and patches),
// so 2000 mutants take about a minute in Release on one core; the mutations can still hit the
// cheap settings themselves.
//
// For investigation only (the test's defaults are its contract):
//   CANDELA_MUTANTS=N          mutants to make (default 2000)
//   CANDELA_MUTANT_FIRST=I     start at mutant I (the sequence does not depend on it)
//   CANDELA_MUTANT_SKIP=I,J    leave these out (e.g. crashers, to see the rest)
//   CANDELA_MUTANT_LOG=1       print each mutant's index and mutations before running it
//   CANDELA_MUTANT_ERRORS=1    print the error of each mutant refused at load
//   CANDELA_MUTANT_DUMP=DIR    write each failing mutant (and current.json, the one running)
//   CANDELA_MUTANT_FORK=1      run each mutant in a child process, so that crashes are counted
//                              (the signal) and the survey goes on (docs/RELIABILITY.md)
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <random>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/core/parallel.h"
#include "candela/core/render_control.h"
#include "candela/job/render_job.h"
#include "candela/scene/json_reader.h"
#include "candela/scene/scene_json.h"

namespace candela {
namespace {

using scene_json::Json;
namespace fs = std::filesystem;

constexpr uint64_t kSeed = 17;         // issue 17
constexpr double kHangSeconds = 10.0;  // the acceptance's limit per mutant
const char* const kIntegrators[] = {"local", "whitted", "path", "radiosity", "photon", "sppm"};
// Scenes whose spheres and curved meshes tessellate into thousands of radiosity patches (one per
// surface at least): O(N^2) form factors take 5 to 60 s at 16x16 even at the cheap settings
// below (measured), so their radiosity mutants render with path instead.
const std::set<std::string> kNoRadiosity = {"cornell_mirror_glass.json",
                                            "fig6_6.json",
                                            "foggy_street.json",
                                            "foggy_street_medium.json",
                                            "jade.json",
                                            "materials.json",
                                            "skin_like.json"};

struct Base {
  std::string name;  // scenes/NAME
  Json doc;
};

// The example scenes, each made cheap: 16x16, 1 spp, few photons and patches.
std::vector<Base> example_scenes() {
  std::vector<Base> scenes;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(CANDELA_SOURCE_DIR) / "scenes"))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    std::ifstream in(f);
    std::stringstream text;
    text << in.rdbuf();
    Json doc = Json::parse(text.str());
    if (doc.contains("camera") && doc["camera"].is_object()) doc["camera"]["resolution"] = {16, 16};
    Json& render = doc["render"];
    render["spp"] = 1;
    render.erase("time");
    render["photon"].update(Json{{"count", 2000}, {"caustic_count", 2000}, {"gather_rays", 4}});
    render["sppm"].update(Json{{"photons", 2000}});
    render["radiosity"].update(
        Json{{"patches", 64}, {"display", "flat"}, {"hemicube_res", 4}, {"reciprocal", false}});
    for (const char* name : {"path", "photon", "sppm"})  // subsurface (jade, skin_like)
      render[name].update(Json{{"dipole_spacing", 1}, {"dipole_single", false}});
    scenes.push_back({f.filename().string(), std::move(doc)});
  }
  return scenes;
}

// Every node of `doc` (containers included) as a JSON pointer.
void collect(const Json& node, const Json::json_pointer& at, std::vector<Json::json_pointer>& out) {
  out.push_back(at);
  if (node.is_object())
    for (auto it = node.begin(); it != node.end(); ++it) collect(it.value(), at / it.key(), out);
  else if (node.is_array())
    for (size_t i = 0; i < node.size(); ++i) collect(node[i], at / i, out);
}

struct Mutant {
  std::string text;
  std::string integrator;
  std::string what;  // the mutations, for messages
};

class Mutator {
 public:
  explicit Mutator(uint64_t seed) : rng_(seed) {}

  Mutant make(const std::vector<Base>& bases) {
    const Base& base = bases[pick(bases.size())];
    Json doc = base.doc;
    Mutant m;
    m.integrator = kIntegrators[pick(std::size(kIntegrators))];
    if (m.integrator == "radiosity" && kNoRadiosity.count(base.name)) m.integrator = "path";
    m.what = base.name + " -i " + m.integrator + ":";
    std::string deep;  // replaces the string "\x01deep" after dumping (too deep to build)
    const int count = 1 + static_cast<int>(pick(3));
    for (int k = 0; k < count; ++k) mutate(doc, m.what, deep);
    m.text = doc.dump(-1, ' ', false, Json::error_handler_t::replace);
    if (!deep.empty()) {
      const size_t at = m.text.find("\"\\u0001deep\"");
      if (at != std::string::npos) m.text.replace(at, 12, deep);
    }
    if (pick(10) == 0) {  // truncated text
      const size_t keep = pick(m.text.size() + 1);
      m.text.resize(keep);
      m.what += " truncate@" + std::to_string(keep);
    }
    return m;
  }

 private:
  uint64_t pick(uint64_t n) { return n == 0 ? 0 : rng_() % n; }

  // A node of the document: first a kind of node (its pointer with array indices as '#', e.g.
  // /shapes/#/vertices/#/#) uniformly, then a node of that kind, so that the thousands of mesh
  // numbers do not crowd out the camera, lights, materials and settings.
  Json::json_pointer pick_node(const std::vector<Json::json_pointer>& nodes) {
    std::map<std::string, std::vector<size_t>> kinds;
    for (size_t i = 1; i < nodes.size(); ++i) {
      std::string kind;
      for (const std::string& token : split_pointer(nodes[i]))
        kind += "/" + (!token.empty() && std::all_of(token.begin(), token.end(), ::isdigit)
                           ? std::string("#")
                           : token);
      kinds[kind].push_back(i);
    }
    auto kind = kinds.begin();
    std::advance(kind, static_cast<long>(pick(kinds.size())));
    return nodes[kind->second[pick(kind->second.size())]];
  }
  static std::vector<std::string> split_pointer(const Json::json_pointer& p) {
    std::vector<std::string> tokens;
    for (Json::json_pointer q = p; !q.empty(); q = q.parent_pointer()) tokens.push_back(q.back());
    return {tokens.rbegin(), tokens.rend()};
  }

  void mutate(Json& doc, std::string& what, std::string& deep) {
    std::vector<Json::json_pointer> nodes;
    collect(doc, Json::json_pointer(), nodes);
    const Json::json_pointer at = pick_node(nodes);
    Json& node = doc[at];
    const std::string where = " " + at.to_string();
    switch (pick(8)) {
      case 0: {  // delete a key
        const Json::json_pointer parent = at.parent_pointer();
        Json& p = doc[parent];
        if (p.is_object()) {
          p.erase(at.back());
          what += " delete" + where;
          return;
        }
        [[fallthrough]];
      }
      case 1: {  // change the type
        static const Json kValues[] = {
            "NaN",          "",     0, -1, true, nullptr, Json::array(), Json::object(), Json{1, 2},
            Json{{"a", 1}}, "1e308"};
        node = kValues[pick(std::size(kValues))];
        what += " type" + where + "=" + node.dump();
        return;
      }
      case 2:
      case 3: {  // an extreme number (at a number if there is one near)
        static const Json kNumbers[] = {1e308,
                                        -1e308,
                                        9223372036854775808.0,
                                        1e-300,
                                        0,
                                        -0.0,
                                        9007199254740993ull,
                                        1e12,
                                        -1e12,
                                        1e30,
                                        -1,
                                        4294967296ull,
                                        2147483648ull,
                                        1e200};
        Json::json_pointer target = at;
        for (int tries = 0; tries < 20 && !doc[target].is_number(); ++tries)
          target = pick_node(nodes);
        doc[target] = kNumbers[pick(std::size(kNumbers))];
        what += " number " + target.to_string() + "=" + doc[target].dump();
        return;
      }
      case 4: {  // a number as a string
        static const char* const kStrings[] = {"NaN", "inf", "-inf", "1e999", "0x10"};
        node = kStrings[pick(std::size(kStrings))];
        what += " string" + where + "=" + node.dump();
        return;
      }
      case 5: {  // duplicate array items
        if (node.is_array() && !node.empty()) {
          const Json item = node[pick(node.size())];
          const size_t copies = 1 + pick(pick(2) ? 3 : 200);
          for (size_t i = 0; i < copies; ++i) node.push_back(item);
          what += " duplicate" + where + " x" + std::to_string(copies);
          return;
        }
        node = Json::array({node, node});
        what += " pair" + where;
        return;
      }
      case 6: {  // deep nesting (arrays or objects), at most once per mutant
        if (!deep.empty()) return;
        static const size_t kDepths[] = {64, 300, 5000, 100000};
        const size_t depth = kDepths[pick(std::size(kDepths))];
        const bool arrays = pick(2) == 0;
        deep.reserve(depth * 6);
        for (size_t i = 0; i < depth; ++i) deep += arrays ? "[" : "{\"a\":";
        deep += "1";
        for (size_t i = 0; i < depth; ++i) deep += arrays ? "]" : "}";
        node =
            "\x01"
            "deep";
        what += " nest" + where + (arrays ? " [x" : " {x") + std::to_string(depth);
        return;
      }
      default: {  // a long string, or an unknown key with a NUL byte
        if (pick(2) == 0) {
          node = std::string(100000, 'x');
          what += " long-string" + where;
        } else if (node.is_object()) {
          node[std::string("k\0ey", 4)] = 1;
          what += " nul-key" + where;
        } else {
          node = Json{{"unknown", node}};
          what += " wrap" + where;
        }
        return;
      }
    }
  }

  std::mt19937_64 rng_;
};

// Cancels the armed render after kHangSeconds (an integrator that polls stops; the test then
// reports the hang when it returns).
class Watchdog {
 public:
  Watchdog()
      : thread_([this] {
          std::unique_lock lock(mutex_);
          while (!stop_) {
            if (control_ && control_->elapsed_s() > kHangSeconds) control_->cancel = true;
            cv_.wait_for(lock, std::chrono::milliseconds(100));
          }
        }) {}
  ~Watchdog() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void arm(RenderControl* control) {
    std::lock_guard lock(mutex_);
    control_ = control;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  RenderControl* control_ = nullptr;
  bool stop_ = false;
  std::thread thread_;
};

// Every value finite; `no_hit_inf`: +inf allowed (the depth AOV's value where no ray hit,
// film/film.cpp).
bool all_finite(const std::vector<float>& values, bool no_hit_inf = false) {
  return std::all_of(values.begin(), values.end(), [&](float v) {
    return std::isfinite(v) || (no_hit_inf && v == std::numeric_limits<float>::infinity());
  });
}

// "" if the mutant passes, else the class of failure and what was seen.
// Runs one mutant; *rendered says whether it loaded and rendered (rather than being refused).
std::string run_mutant(const Mutant& m, const std::string& scene_path, Watchdog& watchdog,
                       bool* rendered = nullptr) {
  RenderControl control;
  control.threads = 1;
  control.spp = 1;
  control.time_budget_s = kHangSeconds;
  watchdog.arm(&control);
  std::string failure;
  try {
    Scene scene = load_scene_from_string(m.text, scene_path);
    scene.camera.width = 16;
    scene.camera.height = 16;
    scene.render.spp = 1;
    scene.render.integrator = m.integrator;
    scene.render.integrator_pointer.clear();
    const RenderResult r = render_scene(scene, control);
    if (!all_finite(r.film->resolve().rgb)) failure = "non-finite image";
    for (const ImageLayer& layer : r.film->aov_layers())
      if (failure.empty() && !all_finite(layer.data, layer.name == "depth"))
        failure = "non-finite AOV layer '" + layer.name + "'";
    if (rendered) *rendered = true;
  } catch (const InputError& e) {
    // a clean rejection
    if (std::getenv("CANDELA_MUTANT_ERRORS")) std::fprintf(stderr, "refused: %.300s\n", e.what());
  } catch (const std::exception& e) {
    failure = std::string("exception other than InputError: ") + e.what();
  }
  watchdog.arm(nullptr);
  if (control.elapsed_s() > kHangSeconds)
    failure = "hang: " + std::to_string(control.elapsed_s()) + " s" +
              (failure.empty() ? "" : "; " + failure);
  return failure;
}

// run_mutant in a child process: a signal is a crash, 2 x kHangSeconds a hang.
std::string run_mutant_forked(const Mutant& m, const std::string& scene_path) {
  int fds[2];
  if (::pipe(fds) != 0) return "pipe failed";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    Watchdog watchdog;
    const std::string f = run_mutant(m, scene_path, watchdog);
    [[maybe_unused]] const ssize_t n = ::write(fds[1], f.data(), f.size());
    ::_exit(0);
  }
  ::close(fds[1]);
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  std::string failure;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() - start >
        std::chrono::duration<double>(2 * kHangSeconds)) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      failure = "hang: killed after " + std::to_string(2 * kHangSeconds) + " s";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;) failure.append(buffer, n);
  ::close(fds[0]);
  if (failure.empty() && WIFSIGNALED(status))
    failure = "crash: signal " + std::to_string(WTERMSIG(status));
  return failure;
}

size_t env_size(const char* name, size_t fallback) {
  const char* v = std::getenv(name);
  return v ? static_cast<size_t>(std::strtoull(v, nullptr, 10)) : fallback;
}

TEST(SceneMutation, ExampleScenesMutantsFailCleanlyOrRenderFiniteImages) {
  set_log_level(LogLevel::kQuiet);
  ThreadLimit one_thread(1);
  const std::vector<Base> bases = example_scenes();
  ASSERT_GE(bases.size(), 10u);
  const size_t count = env_size("CANDELA_MUTANTS", 2000);
  const size_t first = env_size("CANDELA_MUTANT_FIRST", 0);
  std::set<size_t> skip;
  if (const char* s = std::getenv("CANDELA_MUTANT_SKIP")) {
    std::stringstream list(s);
    for (std::string item; std::getline(list, item, ',');) skip.insert(std::stoull(item));
  }
  const bool log = std::getenv("CANDELA_MUTANT_LOG") != nullptr;
  const bool forked = std::getenv("CANDELA_MUTANT_FORK") != nullptr;
  const char* dump = std::getenv("CANDELA_MUTANT_DUMP");
  if (dump) fs::create_directories(dump);

  Mutator mutator(kSeed);
  Watchdog watchdog;
  std::vector<std::string> failures;
  std::vector<std::pair<double, std::string>> times;  // the slowest, printed at the end
  size_t rendered_count = 0;
  for (size_t i = 0; i < first + count; ++i) {
    const Mutant m = mutator.make(bases);
    if (i < first || skip.count(i)) continue;
    if (log) std::fprintf(stderr, "mutant %zu: %s\n", i, m.what.c_str());
    if (dump) std::ofstream(fs::path(dump) / "current.json", std::ios::binary) << m.text;
    const std::string scene_path = std::string(CANDELA_SOURCE_DIR) + "/scenes/mutant.json";
    const auto start = std::chrono::steady_clock::now();
    bool rendered = false;
    const std::string failure =
        forked ? run_mutant_forked(m, scene_path) : run_mutant(m, scene_path, watchdog, &rendered);
    rendered_count += rendered;
    times.emplace_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
        std::to_string(i) + " (" + m.what.substr(0, 200) + ")");
    if (failure.empty()) continue;
    failures.push_back("mutant " + std::to_string(i) + " (" + m.what + "): " + failure);
    if (dump)
      std::ofstream(fs::path(dump) / ("mutant_" + std::to_string(i) + "_" + m.integrator + ".json"),
                    std::ios::binary)
          << m.text;
  }
  std::sort(times.rbegin(), times.rend());
  double total = 0.0;
  for (const auto& t : times) total += t.first;
  std::printf("%zu mutants in %.1f s: %zu loaded and rendered, the others refused at load; the "
              "slowest:\n",
              times.size(), total, rendered_count);
  for (size_t k = 0; k < std::min<size_t>(8, times.size()); ++k)
    std::printf("  %.2f s  mutant %s\n", times[k].first, times[k].second.c_str());
  for (const std::string& f : failures) ADD_FAILURE() << f.substr(0, 400);
  EXPECT_TRUE(failures.empty()) << failures.size() << " of " << count << " mutants failed";
  // Not vacuous: a loader that refused everything would pass the checks above. With the default
  // seed and count 122 mutants (6 %) load and render (most mutations make a scene invalid: 17 %
  // nest too deep, 10 % are truncated, extreme numbers are refused by the limits); 50 is the floor.
  if (!forked && first == 0 && skip.empty() && count == 2000) {
    EXPECT_GE(rendered_count, 50u) << "too few mutants loaded: the mutations or the limits are off";
  }
}

}  // namespace
}  // namespace candela
