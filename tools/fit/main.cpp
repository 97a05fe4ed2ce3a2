// planing-fit: fits a captive-test campaign to the hydrodynamic term-list model and writes
// the coefficient file, a JSON summary, a Markdown report and SVG plots. Parsing, calling
// libfit and reporting only.
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <cmath>
#include <string>

#include "common/exit_codes.hpp"
#include "common/options.hpp"
#include "common/output_folder.hpp"
#include "libfit/campaign_io.hpp"
#include "libfit/fit_model.hpp"
#include "libfit/fit_output.hpp"
#include "libfit/regression.hpp"
#include "libfit/run_analysis.hpp"
#include "libsim/conventions.hpp"
#include "libsim/errors.hpp"
#include "libsim/vessel_io.hpp"

namespace po = boost::program_options;
namespace tools = planing::tools;

namespace {
constexpr const char* kTool = "planing-fit";
constexpr int kExitFitFailed = tools::kExitNumericalFailure;
constexpr const char* kSoftware = "PlaningKit planing-fit 0.1";

// Accepted reference conditions: a towing-tank model runs at up to about 15 m/s, trims of
// planing models stay within +-15 deg; the bounds leave room and stop a typing error.
const tools::Range kReferenceSpeedRange{0.0, 50.0, true, false};
const tools::Range kReferenceTrimRange{-45.0, 45.0, true, true};

std::string Today() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", std::gmtime(&now));
  return text;
}
}  // namespace

int main(int argc, char** argv) {
  tools::InstallInterruptHandling(kTool);
  try {
    std::string campaign_folder, model_file, base_vessel, output, loss;
    double reference_speed = 0.0, reference_draught = 0.0, reference_trim_deg = 0.0;
    bool no_loro = false;
    tools::CommonOptions common;
    po::options_description opts(
        "planing-fit: fits a captive-test campaign (DESIGN.md section 6 format) to the term-list\n"
        "hydrodynamic model with Ceres; every coefficient gets a standard error.\n"
        "Units: SI; angles in degrees in flags. Outputs in --output: coefficients.yaml (a vessel file\n"
        "planing-simulate reads), fit_summary.json, report.md and SVG plots.\n\nOptions");
    opts.add_options()("help,h", "this text")("campaign", po::value(&campaign_folder), "campaign folder (required)")(
        "model", po::value(&model_file), "model file (YAML, libfit/fit_model.hpp); default: the planing model")(
        "base-vessel", po::value(&base_vessel),
        "vessel file whose particulars, appendages and restoring the coefficient file keeps")(
        "reference-speed-mps", po::value(&reference_speed), "reference speed (default: mean of the runs)")(
        "reference-draught-m", po::value(&reference_draught), "reference draught (default: the model's design draught)")(
        "reference-trim-deg", po::value(&reference_trim_deg), "reference trim (default: mean of the runs)")(
        "loss", po::value(&loss)->default_value("none"), "robust loss: none | huber | cauchy (scale 3 sigma)")(
        "no-loro", po::bool_switch(&no_loro), "skip the leave-one-run-out prediction errors")(
        "output", po::value(&output)->default_value("output/fit"), "output folder");
    tools::AddCommonOptions(opts, &common);
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, opts), vm);
    po::notify(vm);
    if (vm.count("help") || argc == 1) {
      std::cout << opts << "\nExit code 3: the fit failed (did not converge or no usable runs).\n" << tools::ExitCodeHelp();
      return 0;
    }
    tools::ApplyCommonOptions(common);
    const bool quiet = common.quiet;
    if (campaign_folder.empty()) throw libsim::InputError("--campaign: expected a campaign folder, got none (see --help)");
    tools::CheckInputFolder("--campaign", campaign_folder);
    if (!model_file.empty()) tools::CheckInputFile("--model", model_file);
    if (!base_vessel.empty()) tools::CheckInputFile("--base-vessel", base_vessel);
    if (vm.count("reference-speed-mps")) {
      tools::CheckRange("--reference-speed-mps", reference_speed, kReferenceSpeedRange, "a carriage speed", "m/s");
    }
    if (vm.count("reference-trim-deg")) {
      tools::CheckRange("--reference-trim-deg", reference_trim_deg, kReferenceTrimRange, "a trim", "deg");
    }
    if (loss != "none" && loss != "huber" && loss != "cauchy") {
      throw libsim::InputError("--loss: expected none, huber or cauchy, got " + libsim::QuoteForMessage(loss));
    }
    auto say = [&](const std::string& text) {
      if (!quiet) std::fprintf(stderr, "planing-fit: %s\n", text.c_str());
    };
    const libfit::Campaign campaign = libfit::LoadCampaign(campaign_folder);
    if (vm.count("reference-draught-m")) {
      tools::CheckRange("--reference-draught-m", reference_draught, {0.0, campaign.info.model.length, true, false},
                        "a draught", "m", "up to the model's length Lpp");
    }
    tools::OutputFolder out(output, kTool, {"--output", common.overwrite, {campaign_folder, model_file, base_vessel}});
    say("campaign " + campaign.info.name + ": " + std::to_string(campaign.runs.size()) + " runs (" +
        std::to_string(campaign.excluded.size()) + " excluded by the reader)");
    libfit::FitContext context;
    context.campaign_folder = campaign_folder;
    context.info = campaign.info;
    context.software = kSoftware;
    context.date = Today();
    for (const auto& w : campaign.warnings) context.warnings.push_back(w.location + ": " + w.message);
    if (!base_vessel.empty()) context.base = libsim::LoadVesselFile(base_vessel);

    libsim::MassProperties inertia;
    inertia.mass = campaign.info.model.mass;
    inertia.cg_from_cor = campaign.info.model.cg_from_cor;
    inertia.inertia_about_cg = campaign.info.model.inertia_about_cg.asDiagonal();
    std::vector<libfit::AnalysedRun> runs;
    double speed_sum = 0.0, trim_sum = 0.0;
    for (std::size_t i = 0; i < campaign.runs.size(); ++i) {
      std::vector<libfit::CampaignWarning> warnings;
      const libfit::RunRecord record = libfit::LoadRunRecord(campaign, campaign.runs[i], &warnings);
      for (const auto& w : warnings) context.warnings.push_back(w.location + ": " + w.message);
      runs.push_back(libfit::AnalyseRun(campaign.runs[i], record, campaign.info.forces_include_inertia, inertia));
      for (const auto& p : runs.back().quality.problems) {
        context.warnings.push_back("run " + campaign.runs[i].run_id + " excluded: " + p);
        if (!quiet) std::fprintf(stderr, "planing-fit: warning: run %s excluded: %s\n", campaign.runs[i].run_id.c_str(), p.c_str());
      }
      speed_sum += campaign.runs[i].speed;
      trim_sum += campaign.runs[i].trim;
      if (!quiet && ((i + 1) % 100 == 0 || i + 1 == campaign.runs.size())) {
        std::fprintf(stderr, "planing-fit: analysed %zu / %zu runs\n", i + 1, campaign.runs.size());
      }
    }
    const double count = static_cast<double>(std::max<std::size_t>(1, campaign.runs.size()));
    libsim::ReferenceCondition reference;
    reference.speed = vm.count("reference-speed-mps") ? reference_speed : speed_sum / count;
    reference.draught = vm.count("reference-draught-m") ? reference_draught : campaign.info.model.draught;
    reference.trim = vm.count("reference-trim-deg") ? libsim::DegToRad(reference_trim_deg) : trim_sum / count;
    libfit::FitOptions options;
    if (loss == "huber") options.loss = libfit::FitOptions::Loss::kHuber;
    else if (loss == "cauchy") options.loss = libfit::FitOptions::Loss::kCauchy;
    else if (loss != "none") throw libsim::InputError("--loss: expected none, huber or cauchy, got '" + loss + "'");
    const libfit::FitModel model = model_file.empty() ? libfit::DefaultPlaningModel(reference)
                                                      : libfit::LoadFitModel(model_file, reference, &options);
    say("fitting " + std::to_string(model.model.ParameterCount()) + " coefficients");
    const libfit::FitResult fit = libfit::FitCampaign(runs, model, options);
    say("solver: " + fit.termination);
    if (fit.observations.empty()) {
      std::fprintf(stderr, "planing-fit: fit failed: no usable run\n");
      return kExitFitFailed;
    }
    const std::vector<double> loro = no_loro ? std::vector<double>(runs.size(), std::nan(""))
                                             : libfit::LeaveOneRunOut(runs, model, fit, options);
    libfit::WriteFitOutputs(out.staging(), context, runs, model, fit, loro);
    out.Commit();
    say("wrote " + output + "/coefficients.yaml, fit_summary.json, report.md");
    if (!fit.undetermined.empty()) say(std::to_string(fit.undetermined.size()) + " coefficients not determined by these tests (see report.md)");
    if (!fit.converged) {
      std::fprintf(stderr, "planing-fit: fit failed: %s\n", fit.termination.c_str());
      return kExitFitFailed;
    }
    return 0;
  } catch (...) {
    return tools::ReportFailure(kTool, "fit failed");
  }
}
