#pragma once
// What read_counts (counts.hpp) refuses or warns about beyond the format itself (docs/formats.md,
// "Rules" and "Limits"):
// - a count above kMaxHourlyFlow (refused at its row, before anything is sized by it);
// - a row given twice: same site, interval, approach, movement, vehicle class and date (refused
//   with both lines; rows that differ by vehicle class are summed);
// - interval lengths that do not divide the longest one (10 and 15 minutes), and intervals off
//   its grid (one site 5 minutes late): refused at the line of the interval (counts/grid.hpp);
//   shorter intervals that do divide it are summed to it, with a warning per site;
// - a movement above kLaneSaturationFlow: warned about, naming its busiest interval.

namespace crossroads::counts {

// In vehicles per hour of the interval, per movement. Above one lane's saturation flow (HCM's base
// rate) a movement is possible only where it has several lanes; the cap (twenty such lanes) is
// beyond any real turning movement: 10,000 vehicles in 15 minutes.
inline constexpr double kLaneSaturationFlow = 1900;
inline constexpr double kMaxHourlyFlow = 40000;

}  // namespace crossroads::counts
