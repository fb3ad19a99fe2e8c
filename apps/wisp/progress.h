#pragma once
// Progress of a run on stderr: a bar redrawn in place on a terminal, plain
// lines at every tenth of the run otherwise (logs, CI).

#include "wisp/run.h"

namespace wisp::cli {

class ProgressReporter {
 public:
  ProgressReporter(bool quiet, bool terminal) : quiet_(quiet), terminal_(terminal) {}
  void update(const RunProgress& p);
  void finish();

 private:
  bool quiet_, terminal_;
  bool drawn_ = false;
  int next_line_frame_ = 0;
};

}  // namespace wisp::cli
