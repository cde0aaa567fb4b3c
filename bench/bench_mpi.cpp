// The messages' cost under mpirun -n 2, for the cost model of docs/mpi.md:
//   mpirun -n 2 build/spp_bench_mpi
// rank 0 sends a message of each size to rank 1, which answers with the same
// bytes, many times over; the time of a round trip is printed for spp's own
// send() and poll(), spinning or through receive() (the back-off with which
// every rank waits) and for MPI_Send / MPI_Recv alone. Not Google Benchmark:
// two processes time one exchange together.
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "distributed/session.h"

namespace {

using Clock = std::chrono::steady_clock;
namespace d = spp::distributed;

double rawRoundTrip(std::size_t bytes, int rounds) {
  std::string buffer(bytes, 'x');
  const int n = static_cast<int>(bytes);
  MPI_Barrier(MPI_COMM_WORLD);
  const auto start = Clock::now();
  for (int i = 0; i < rounds; ++i) {
    if (d::rank() == 0) {
      MPI_Send(buffer.data(), n, MPI_BYTE, 1, 0, MPI_COMM_WORLD);
      MPI_Recv(buffer.data(), n, MPI_BYTE, 1, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    } else {
      MPI_Recv(buffer.data(), n, MPI_BYTE, 0, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Send(buffer.data(), n, MPI_BYTE, 0, 0, MPI_COMM_WORLD);
    }
  }
  return std::chrono::duration<double>(Clock::now() - start).count() / rounds;
}

double sppRoundTrip(std::size_t bytes, int rounds, bool sleeping) {
  const std::string payload(bytes, 'x');
  MPI_Barrier(MPI_COMM_WORLD);
  const auto start = Clock::now();
  for (int i = 0; i < rounds; ++i) {
    const int other = d::rank() == 0 ? 1 : 0;
    if (d::rank() == 0) d::send(1, d::kPing, payload);
    std::string got;
    if (sleeping) {
      got = d::receive(other)->bytes;
    } else {
      while (true) {
        if (auto m = d::poll(other)) {
          got = m->bytes;
          break;
        }
      }
    }
    if (d::rank() == 1) d::send(0, d::kPing, got);
  }
  return std::chrono::duration<double>(Clock::now() - start).count() / rounds;
}

}  // namespace

int main(int argc, char** argv) {
  d::Session session(argc, argv);
  if (d::size() != 2) {
    std::fprintf(stderr, "run it as: mpirun -n 2 %s\n", argv[0]);
    return session.finish(2);
  }
  d::markJobStarted();
  if (d::rank() == 0)
    std::printf("%10s %14s %14s %20s\n", "bytes", "MPI us", "spp poll us", "spp receive us");
  for (const std::size_t bytes : {8u, 300u, 4096u, 65536u}) {
    const double raw = rawRoundTrip(bytes, 2000);
    const double spin = sppRoundTrip(bytes, 2000, false);
    const double sleep = sppRoundTrip(bytes, 200, true);
    if (d::rank() == 0)
      std::printf("%10zu %14.1f %14.1f %20.1f\n", bytes, raw * 1e6, spin * 1e6, sleep * 1e6);
  }
  return session.finish(0);
}
