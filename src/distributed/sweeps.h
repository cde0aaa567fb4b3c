#pragma once

#include <string>
#include <vector>

#include "pipeline/basins.h"
#include "pipeline/sweep_run.h"
#include "scene/sweep.h"

// `spp diagram` and `spp basins` over the ranks of a job (distributed/farm.h):
// the same points, tables and groups as pipeline::runSweep, runScan and
// findBasins give on one machine. Called on every rank; a worker's process
// ends there (leave()) once the work is done, rank 0 returns the results.
namespace spp::distributed {

// runSweep and runScan's work, by the same settings: a diagram's grid point
// by point, a scan with continuation one initial state (both its branches)
// at a time. Rank 0 writes the table: a grid's rows in grid order as they
// are known, under TABLE.partial until the last one (output::GrowingFile: a
// job that stops keeps there the rows before the first point unfinished,
// and the message names the ranks and points it lacked); a scan's when all
// are done. `onPoint` is told (tasks done, tasks in all).
std::vector<pipeline::SweepPoint> classifySweep(const scene::Sweep& sweep,
                                                const pipeline::SweepSettings& settings,
                                                const pipeline::SweepProgress& onPoint);

pipeline::Basins findBasins(const simulation::RunSpec& run,
                            const std::vector<simulation::InitialState>& starts, unsigned threads,
                            const pipeline::SweepProgress& onRun);

}  // namespace spp::distributed
