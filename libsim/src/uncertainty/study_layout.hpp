#pragma once
// Private helpers of the uncertainty engine shared by its source files: the parameters and
// the numbers of a task, and the layout of the band data.

#include <vector>

#include "libsim/uncertainty/propagation.hpp"

namespace libsim::uncertainty_detail {

/// The parameter values of task `task` (0 central, 1..2P differences, then the samples).
std::vector<double> TaskParameters(const UncertaintyStudy& study, long task);
/// A copy of the study's vessel with its uncertain parameters set to `values`.
Vessel VesselWithParameters(const UncertaintyStudy& study, const std::vector<double>& values);
/// The numbers of a task from its manoeuvre set, in the layout of `layout`; band data only
/// when `with_band` (else NaN).
StudyResults::Task TaskFromSet(const StudyResults& layout, const ManoeuvreSetResult& set, const ManoeuvreRequest& request,
                               std::vector<double> parameters, bool with_band);
/// Points of a run's heading grid (0 unless a turning circle with a band).
int HeadingGridPoints(const StudyResults::Run& run);
/// Band numbers per task, all runs.
long BandSize(const StudyResults& results);
/// Metric and flag numbers per task, all runs.
long ValueCount(const StudyResults& results);

}  // namespace libsim::uncertainty_detail
