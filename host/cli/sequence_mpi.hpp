// A sequence render spread over the ranks of an MPI job:
//   mpirun -np N clraster render SCENE --frames A:B -o out/frame-%04d.png
// Rank 0 plans the run (plan_sequence: range, shard, --resume) and hands out
// frames one at a time as ranks ask; every rank, rank 0 included, has its own
// renderer and OpenCL context and renders what it is handed; the finished
// frames' manifest lines go back to rank 0, the one writer of the manifest,
// of the claim log beside it (which frame went to which rank, when) and of
// the progress line. docs/performance.md ("Frames over MPI") says why and
// what it costs.
#pragma once

#include "cli/sequence.hpp"

#include <string>

namespace clr::sequence {

// The size of the job when an MPI launcher (mpirun, srun) started this
// process as one of several ranks; 1 otherwise. Read from the launcher's
// environment, so it works in a build without MPI too.
int launcher_world_size();
// Whether this clraster was built with MPI (CMake option CLRASTER_MPI).
bool built_with_mpi();
// Whether this process is rank 0 of such a job (or not started by one).
bool launcher_rank_zero();

// "claims.jsonl", or "claims-I-of-N.jsonl" for a shard of N > 1.
std::string claim_log_name(const Shard& shard);

// Renders the frames of `options` as one rank of the MPI job, `threads` PoCL
// workers per rank (0: the CPUs this rank may use, shared with the other
// ranks on its machine). Returns whether this is rank 0. In a build without
// MPI (CLRASTER_MPI=OFF) it throws, saying so.
bool run_sequence_mpi(const Scene& scene, const RenderOptions& render, const std::string& pattern,
                      const SequenceOptions& options, int threads);

} // namespace clr::sequence
