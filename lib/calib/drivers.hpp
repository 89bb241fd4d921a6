#pragma once
// Calibrating drivers to a saturation flow: the Krauss `sigma` (driver imperfection) of SUMO's
// default car that discharges a standing queue at a target rate.
//
// Saturation flow is what a signalised corridor's capacity rests on, and the field states it:
// Synchro's IdealFlow is 1900 veh/h per lane. SUMO's default car (sigma 0.5) discharges a queue
// at about 1775 veh/h per lane on a straight 50 km/h road, so with it every approach carries 7%
// less than the timing was designed for (Chattanooga PM: 92.7% of movement-intervals under GEH
// 5 with the default, 95.0% with the calibrated sigma 0.33).
//
// The measurement: one lane 600 m long ending at a signal that is red for 200 s while 60 cars
// queue, then green; the flow is 3600 over the mean headway at the stop line from the 5th to the
// 40th car (after the start-up loss), averaged over three seeds. Flow falls as sigma rises, so
// sigma is found by bisection on [0, 1].
#include "net/network.hpp"
#include "sumo/xml.hpp"

#include <filesystem>
#include <vector>

namespace crossroads::calib {

struct SaturationOptions {
    double speed = net::kDefaultSpeed;  // m/s, the road's limit
    std::vector<int> seeds{1, 2, 3};
    int iterations = 8;  // bisection steps (sigma to within 1/256)
};

// Queue discharge rate (veh/h per lane) of SUMO's default car with this sigma. Runs netconvert
// and sumo in `work_dir` (created; left for inspection).
double measure_saturation_flow(double sigma, const std::filesystem::path& work_dir,
                               const SaturationOptions& options = {});

struct DriverCalibration {
    double target = 0;  // veh/h per lane
    double sigma = 0.5;
    double measured = 0;   // the flow at `sigma`
    bool clamped = false;  // the target lies outside what sigma in [0, 1] reaches
};

DriverCalibration calibrate_sigma(double target_flow, const std::filesystem::path& work_dir,
                                  const SaturationOptions& options = {});

// The vType element that applies a calibration to every vehicle without a type of its own
// (DEFAULT_VEHTYPE), to be written into a route file.
sumo::XmlElements default_vtype(const DriverCalibration& calibration);

}  // namespace crossroads::calib
