// The MPI transport: benchmarks/transport.h over libdta_mpi.so, the plugin of
// benchmarks/mpi_plugin_api.h, loaded with dlopen only when needed
// (docs/model.md#distributed-runs).
//
//   std::unique_ptr<dta::Transport> t = dta::open_mpi_transport(forced);
//   if (t) { ... t->rank(), t->size() ... }   // destroyed: MPI_Finalize
//
// dta runs under a launcher when its environment has OMPI_COMM_WORLD_SIZE (Open MPI's mpirun),
// PMI_SIZE or PMI_RANK (Slurm's srun, MPICH's Hydra) or PMIX_RANK (PMIx launchers).
#pragma once

#include <memory>
#include <string>

#include "benchmarks/transport.h"

namespace dta {

struct LauncherInfo {
  bool launched = false;  // one of the launcher's variables is set
  int size = -1;          // the job's size from the environment; -1: not given there
  std::string variable;   // the variable that told, e.g. "OMPI_COMM_WORLD_SIZE=3"
};

// What the environment says about a launcher; throws dta::Error on a size that is not a number.
LauncherInfo launcher_from_env();

// $DTA_MPI_PLUGIN if set, else libdta_mpi.so in the folder of the running program.
std::string mpi_plugin_path();

// The job's transport, or nullptr to run as one process: without a launcher (unless `forced`),
// or under a launcher of size 1 without the plugin. Throws dta::Error naming the plugin when it
// is needed (forced, or a launcher of another size than 1) but cannot be loaded or started.
std::unique_ptr<Transport> open_mpi_transport(bool forced);

// Makes SIGTERM (what a launcher sends the other ranks when one dies) print `message` on
// standard error and end the process with status 143, instead of ending it silently.
void print_on_sigterm(const std::string& message);

}  // namespace dta
