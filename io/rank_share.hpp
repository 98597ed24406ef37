// Which of a run's MPI ranks this process is, for the files every rank writes at once (parallel HDF5:
// io/frames_writer.hpp, io/checkpoint_file.hpp). The default is a run on one rank, which writes alone.
#pragma once

namespace tpd::io {

struct RankShare {
  int rank = 0;
  int ranks = 1;
  bool shared() const { return ranks > 1; }
};

}  // namespace tpd::io
