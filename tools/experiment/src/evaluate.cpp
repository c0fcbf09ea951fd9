// SPDX-License-Identifier: Apache-2.0
// `streak-experiment evaluate`: a saved session checkpoint on the test days of any dataset with
// the checkpoint's vocabulary size (new test days, another household), printed as the report's
// per-household tables (Markdown) or as the evaluation JSON.
#include <spdlog/spdlog.h>

#include "io.hpp"
#include "report_data.hpp"
#include "streak/eval/evaluation.hpp"
#include "streak/eval/first_move.hpp"
#include "streak/eval/json.hpp"
#include "streak/eval/parallel_evaluation.hpp"
#include "streak/experiment/experiment.hpp"
#include "streak/learn/gtm_predictor.hpp"
#include "streak/learn/model_mask.hpp"
#include "streak/learn/strategy_checkpoint.hpp"
#include "streak/model/gtm.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// OUT/<strategy>/session_K from any of session_K, session_K.json, session_K.ckpt.
fs::path checkpoint_base(const fs::path& given) {
  const std::string ext = given.extension().string();
  if (ext == ".json" || ext == ".ckpt") {
    fs::path base = given;
    base.replace_extension();
    return base;
  }
  return given;
}

}  // namespace

Status evaluate_checkpoint(const EvaluateOptions& options, std::ostream& out) {
  const auto horizon = scene::Horizon::from_minutes(options.horizon_min);
  if (!horizon) return horizon.error();
  if (Status status = validate_rule_options(options.rule, options.sweep_ratios); !status) {
    return status;
  }
  if (Status status = validate_threads(options.n_threads); !status) return status;
  const fs::path base = checkpoint_base(options.checkpoint);
  auto checkpoint = learn::load_strategy_checkpoint(base);
  if (!checkpoint) return checkpoint.error();
  auto dataset = scene::load_dataset(options.data_dir);
  if (!dataset) return dataset.error();
  if (dataset->vocabulary.size() != checkpoint->model.n_nodes) {
    return make_error(ErrorCode::kValidation,
                      "{}: the dataset has N = {} nodes, the checkpoint {} was trained on N = {}",
                      options.data_dir.string(), dataset->vocabulary.size(), base.string(),
                      checkpoint->model.n_nodes);
  }
  const model::DynamicMask mask = learn::model_mask(dataset->vocabulary);
  if (Status status =
          model::check_checkpoint_layout(checkpoint->model, model::ParamLayout(mask.n_nodes()));
      !status) {
    return status;
  }
  const model::Gtm<float> gtm(mask, Eigen::VectorXf(checkpoint->model.params));
  const eval::PredictorFactory copy_of_model = [&] {
    return learn::gtm_predictor_copy(gtm, checkpoint->strategy);
  };
  const std::int32_t n_threads = evaluation_threads(options.n_threads);
  const Eigen::MatrixXf eval_mask = dataset->vocabulary.dynamic_mask();
  eval::EvaluationOptions eval_options;
  eval_options.rule = options.rule;
  eval_options.sweep_ratios = options.sweep_ratios;

  std::vector<std::int32_t> households = options.households;
  const auto n_households = static_cast<std::int32_t>(dataset->households.size());
  if (households.empty()) {
    for (std::int32_t h = 0; h < n_households; ++h) households.push_back(h);
  }
  const std::size_t l = horizon->index();
  json results = json::array();
  std::string table = fmt::format(
      "## {} after LS{} ({}) on {} — horizon {} min\n\n"
      "| Household | Moved Correct | Moved Wrong | Moved Missed | Unmoved Correct | Unmoved Wrong "
      "| correct / wrong / missed / fp / tn |\n|---|---|---|---|---|---|---|\n",
      checkpoint->strategy, checkpoint->session,
      checkpoint->metadata.value("household", std::string("?")), options.data_dir.string(),
      options.horizon_min);
  std::vector<Percentages> per_household;
  for (const std::int32_t h : households) {
    if (h < 0 || h >= n_households) {
      return make_error(ErrorCode::kConfig, "--households: {} is not in 0..{}", h,
                        n_households - 1);
    }
    const scene::Household& household = dataset->households[static_cast<std::size_t>(h)];
    const eval::EvaluationResult result = eval::evaluate_household_in_parallel(
        copy_of_model, household, h, eval_mask, eval_options, n_threads);
    json j = result;
    j["household_name"] = household.name;
    results.push_back(j);
    const eval::OutcomeCounts& c = result.by_lookahead[l];
    const Percentages p = percentages(c);
    per_household.push_back(p);
    table += fmt::format(
        "| {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {} / {} / {} / {} / {} |\n",
        household.name, p[0], p[1], p[2], p[3], p[4], c.n_moved_correct, c.n_moved_wrong,
        c.n_moved_missed, c.n_unmoved_wrong, c.n_unmoved_correct);
  }
  const Percentages mean = mean_percentages(per_household);
  table += fmt::format("| mean | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | |\n", mean[0],
                       mean[1], mean[2], mean[3], mean[4]);
  if (options.json) {
    out << json{{"checkpoint", base.string()},
                {"strategy", checkpoint->strategy},
                {"session", checkpoint->session},
                {"data_dir", options.data_dir.string()},
                {"evaluations", results}}
               .dump(1)
        << "\n";
  } else {
    out << table;
  }
  return ok_status();
}

}  // namespace streak::experiment
