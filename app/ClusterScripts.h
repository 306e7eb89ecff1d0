#pragma once
/// The scripts `eurosim experiment plan --scheduler slurm|parallel` writes: every job of an experiment as a
/// task of a Slurm array job (then the merge as a job that depends on it), or as a line of a GNU parallel
/// job file (then the merge). Each task runs `eurosim experiment run ... --job K --resume`, so a script run
/// again after a failure or a cancellation runs only the jobs whose file is missing.
#include <cstddef>
#include <string>
#include <vector>

namespace eurosim::app {

/// `s` quoted for a POSIX shell where it needs it (`'...'`, with `'` as `'\''`).
std::string shell_quote(const std::string& s);

/// One experiment's jobs as the scheduler runs them.
struct ClusterJobs {
  std::string name;             ///< the experiment
  std::size_t jobs = 0;         ///< jobs 0..jobs-1
  std::string out_dir;          ///< where its job files and report go (absolute)
  std::string run_arguments;    ///< `experiment run NAME ... --resume` without the program and --job
  std::string merge_arguments;  ///< `experiment merge DIR --out DIR` without the program
};

struct ScriptsWritten {
  std::vector<std::string> files;  ///< every file written
  std::string how_to_run;          ///< the command that starts it all
  std::string error;               ///< a file that could not be written, and why ("" on success)
};

/// Writes DIR/slurm/NAME.array.sbatch and NAME.merge.sbatch per experiment, and DIR/slurm/submit.sh, which
/// submits each array (`sbatch --array=0-N`) and its merge (`--dependency=afterok:ARRAY`). Logs go to
/// DIR/slurm/logs/. The program is $EUROSIM, else `eurosim` on the PATH (Slurm passes the environment on).
ScriptsWritten write_slurm_scripts(const std::string& dir, const std::vector<ClusterJobs>& experiments);

/// Writes DIR/parallel/jobs.txt (one command per job, every experiment) and DIR/parallel/run.sh, which runs
/// it with GNU parallel on $JOBS workers (default: one per core), then every merge.
ScriptsWritten write_parallel_scripts(const std::string& dir, const std::vector<ClusterJobs>& experiments);

}  // namespace eurosim::app
