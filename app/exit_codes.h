// The exit codes of beadpack and beadpack-gui: the one table (docs/exit-codes.md), used by
// main() and every command. A code is never reused for another meaning.
#pragma once

namespace bp::cli {

enum ExitCode : int {
  kExitOk = 0,           ///< success
  kExitInternal = 1,     ///< internal error, or an output that failed while being written
                         ///< (disk full, I/O error): the previous file is kept, no temp file left
  kExitBadInput = 2,     ///< bad input: flag, number out of range, file, output path, lock held;
                         ///< found before any work starts, one line on stderr
  kExitNotReached = 3,   ///< ran but did not reach its goal (packing not equilibrated, failed sweep
                         ///< runs, a state that became non-finite: last good checkpoint kept)
  kExitInterrupted = 130 ///< stopped by SIGINT or SIGTERM; the checkpoint is resumable
};

}  // namespace bp::cli
