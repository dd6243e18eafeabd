// deformplan_bench --suite=qcqp: the friction-cone QCQP against the inscribed pyramid QP on the
// synthetic frames of contact_frames.h, cold and warm, over 4–256 contacts.
#ifndef DEFORMPLAN_TOOLS_BENCH_QCQP_SUITE_H_
#define DEFORMPLAN_TOOLS_BENCH_QCQP_SUITE_H_

#include <vector>

#include "tools/bench/bench_report.h"

namespace deformplan {

// quick: 4 and 16 contacts, few repetitions (the ctest smoke run).
std::vector<BenchCase> RunQcqpSuite(bool quick);

}  // namespace deformplan

#endif  // DEFORMPLAN_TOOLS_BENCH_QCQP_SUITE_H_
