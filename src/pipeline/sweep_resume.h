#pragma once

#include <string>

#include "pipeline/sweep_run.h"
#include "scene/sweep.h"

namespace spp::pipeline {

// `spp diagram --resume`: the rows a stopped sweep left in TABLE.partial,
// read back for runSweep to go on from. They must be the first points of
// this sweep in grid order (x, y and init as its grid has them, exactly: the
// table's numbers read back to the doubles written); otherwise, or where
// the file is no such table, InputError at the first line that is not. A last
// line without its newline (a row cut short) is dropped. Where the diagram
// tells straight motions apart by elongation, which the table does not hold,
// the straight points among the rows are run again for it (`threads`,
// `exact`: SweepSettings's). Throws IoError where the file cannot be read.
ResumedTable readResumedTable(const scene::Sweep& sweep, const std::string& table, unsigned threads,
                              bool exact);

}  // namespace spp::pipeline
