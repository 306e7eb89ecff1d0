#include "app/ClusterScripts.h"

#include <sys/stat.h>

#include <filesystem>
#include <sstream>
#include <system_error>

#include "core/common/AtomicFile.h"

namespace eurosim::app {
namespace {
namespace fs = std::filesystem;

constexpr const char* kProgram = "\"${EUROSIM:-eurosim}\"";

/// Writes `text` atomically; scripts (`executable`) get mode 0755.
bool write_script(const fs::path& path, const std::string& text, bool executable, ScriptsWritten& out) {
  const WriteResult w = write_file_atomically(path.string(), text);
  if (!w.ok) {
    out.error = w.error;
    return false;
  }
  if (executable && ::chmod(path.c_str(), 0755) != 0) {
    out.error = "cannot make " + path.string() + " executable";
    return false;
  }
  out.files.push_back(path.string());
  return true;
}

bool make_folder(const fs::path& dir, ScriptsWritten& out) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) out.error = "cannot create the folder " + dir.string() + ": " + ec.message();
  return !ec;
}

std::string array_script(const ClusterJobs& e, const fs::path& logs) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# EuroSim experiment " << e.name << ": one array task per job (" << e.jobs << " jobs), written by\n"
    << "# `eurosim experiment plan --scheduler slurm`. A task whose job file is already in " << e.out_dir << "/jobs\n"
    << "# does nothing (--resume), so submitting again runs only the missing jobs. Add your cluster's\n"
    << "# --partition, --time or --account below, or pass them to submit.sh.\n"
    << "#SBATCH --job-name=eurosim-" << e.name << "\n"
    << "#SBATCH --array=0-" << (e.jobs - 1) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << (logs / (e.name + "-%A_%a.out")).string() << "\n"
    << "set -euo pipefail\n"
    << "exec " << kProgram << " " << e.run_arguments << " --job \"$SLURM_ARRAY_TASK_ID\"\n";
  return s.str();
}

std::string merge_script(const ClusterJobs& e, const fs::path& logs) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# EuroSim experiment " << e.name << ": the report from every job file, once the whole array succeeded.\n"
    << "#SBATCH --job-name=eurosim-" << e.name << "-merge\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << (logs / (e.name + "-merge-%j.out")).string() << "\n"
    << "set -euo pipefail\n"
    << "exec " << kProgram << " " << e.merge_arguments << "\n";
  return s.str();
}

}  // namespace

std::string shell_quote(const std::string& s) {
  if (!s.empty() &&
      s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:") == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

ScriptsWritten write_slurm_scripts(const std::string& dir, const std::vector<ClusterJobs>& experiments) {
  ScriptsWritten out;
  const fs::path slurm = fs::path(dir) / "slurm";
  const fs::path logs = slurm / "logs";  // Slurm does not create the folder of --output itself
  if (!make_folder(logs, out)) return out;
  std::ostringstream submit;
  submit << "#!/bin/bash\n"
         << "# Submits every EuroSim experiment planned here as a Slurm array job, and its merge as a job that\n"
         << "# starts once the whole array succeeded (afterok). Options given to this script go to every sbatch,\n"
         << "# e.g. bash submit.sh --partition=short. Safe to run again: finished jobs are skipped.\n"
         << "# The program is $EUROSIM, else eurosim on the PATH (sbatch passes the environment on).\n"
         << "set -euo pipefail\n";
  for (const ClusterJobs& e : experiments) {
    const fs::path array = slurm / (e.name + ".array.sbatch");
    const fs::path merge = slurm / (e.name + ".merge.sbatch");
    if (!write_script(array, array_script(e, logs), false, out)) return out;
    if (!write_script(merge, merge_script(e, logs), false, out)) return out;
    submit << "array=$(sbatch --parsable \"$@\" " << shell_quote(array.string()) << ")\n"
           << "array=${array%%;*}\n"
           << "merge=$(sbatch --parsable \"$@\" --dependency=afterok:\"$array\" " << shell_quote(merge.string())
           << ")\n"
           << "echo \"" << e.name << ": array job $array (" << e.jobs << " tasks), merge job ${merge%%;*}\"\n";
  }
  const fs::path script = slurm / "submit.sh";
  if (!write_script(script, submit.str(), true, out)) return out;
  out.how_to_run = "submit with: bash " + shell_quote(script.string()) + " (the reports appear in each experiment's folder)";
  return out;
}

ScriptsWritten write_parallel_scripts(const std::string& dir, const std::vector<ClusterJobs>& experiments) {
  ScriptsWritten out;
  const fs::path folder = fs::path(dir) / "parallel";
  if (!make_folder(folder, out)) return out;
  std::ostringstream jobs;
  std::ostringstream run;
  const fs::path job_file = folder / "jobs.txt";
  run << "#!/bin/bash\n"
      << "# Runs every job of jobs.txt with GNU parallel on $JOBS workers (default: one per core), then merges\n"
      << "# each experiment's report. Safe to run again: finished jobs are skipped (--resume).\n"
      << "# The program is $EUROSIM, else eurosim on the PATH.\n"
      << "set -euo pipefail\n"
      << "parallel --jobs \"${JOBS:-100%}\" --halt soon,fail=1 --joblog " << shell_quote((folder / "joblog").string())
      << " :::: " << shell_quote(job_file.string()) << "\n";
  for (const ClusterJobs& e : experiments) {
    for (std::size_t k = 0; k < e.jobs; ++k) jobs << kProgram << " " << e.run_arguments << " --job " << k << "\n";
    run << kProgram << " " << e.merge_arguments << "\n";
  }
  if (!write_script(job_file, jobs.str(), false, out)) return out;
  const fs::path script = folder / "run.sh";
  if (!write_script(script, run.str(), true, out)) return out;
  out.how_to_run = "run with: JOBS=N bash " + shell_quote(script.string());
  return out;
}

}  // namespace eurosim::app
