// SPDX-License-Identifier: Apache-2.0
// The raw form's routine reader: the JSON scanner over the bytes as they are (skipping one value,
// as it does for every field it does not read), then the whole reader on them as a routine file
// (plain: gzread reads uncompressed files too), its graphs checked, turned into rows and run
// through the DayAssembler like the raw loader.
#include <cstdint>
#include <string_view>

#include "detail/json_scan.hpp"
#include "fuzz_support.hpp"
#include "streak/scene/day_log.hpp"
#include "streak/scene/raw_reader.hpp"

namespace streak::fuzz {
namespace {

// What read_raw_routine promises of a routine it returns: a graph per time, at most a day's
// states, times in order, and a tree over the household (rooms without a parent, every other node
// with exactly one).
void check_routine(const scene::RawRoutine& routine, const TinyScene& scene) {
  check(!routine.times.empty() && routine.graphs.size() == routine.times.size(),
        "a graph per time");
  check(routine.times.size() <= static_cast<std::size_t>(scene::kMaxStatesPerDay),
        "states within a day's limit");
  for (std::size_t k = 1; k < routine.times.size(); ++k) {
    check(routine.times[k - 1] <= routine.times[k], "times in order");
  }
  const auto n = static_cast<std::size_t>(scene.household.size());
  for (const scene::SparseGraph& graph : routine.graphs) {
    check(graph.parent.size() == n && graph.n_parents.size() == n, "graph over the household");
    for (std::size_t i = 0; i < n; ++i) {
      const bool room = scene::is_room_category(scene.household.nodes()[i].category);
      check(graph.n_parents[i] == (room ? 0 : 1), "a tree: one parent, none for rooms");
      check(graph.parent[i] >= -1 && graph.parent[i] < static_cast<std::int32_t>(n),
            "parent index in range");
    }
  }
}

}  // namespace
}  // namespace streak::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace streak;
  static const fuzz::TinyScene scene = fuzz::tiny_scene();
  static const std::vector<std::int32_t> clothes{50};  // dropped: edges may name it
  static const fuzz::InputFile file(".json");

  const std::string_view text(reinterpret_cast<const char*>(data), size);
  scene::detail::JsonScanner scanner("fuzz.json", text);
  if (Status skipped = scanner.skip_value(); !skipped) {
    fuzz::check(fuzz::names(skipped.error().message, "fuzz.json: byte "), "a scan error's place");
  }

  const auto& path = file.write(data, size);
  auto routine = scene::read_raw_routine(path, scene.household.nodes(), clothes);
  if (!routine) {
    fuzz::check(fuzz::names(routine.error().message, path.string()), "an error names the file");
    return 0;
  }
  fuzz::check_routine(*routine, scene);
  const scene::DayLog log = scene::raw_routine_to_day_log(*routine, scene.household.nodes(),
                                                          scene::Split::kTrain, 0, path.string());
  auto day = scene::assemble_day(log, scene.vocabulary, scene.household);
  if (day) {
    fuzz::check_day(*day, scene.vocabulary);
  } else {
    fuzz::check(fuzz::names(day.error().message, path.string()), "an assembler error names it");
  }
  return 0;
}
