#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "distributed/session.h"
#include "util/elapsed.h"

// What rank 0 knows of the other ranks, for the tasks of a farm (farm.cpp)
// and the frame ranges of a render (render.cpp) alike: who joined, who is
// lost, who said goodbye. How the job ends is the same for both.
namespace spp::distributed {

struct Peer {
  bool joined = false;  // its kReady is read: same inputs as rank 0's
  bool lost = false;    // dead, hung or failed: dealt nothing
  bool bye = false;     // said goodbye: it will call MPI_Finalize
  unsigned threads = 1;
  std::string where = "?";
  // Its last message, or the last work dealt to it: the silence counts from there.
  util::SteadyClock::time_point heard;
};

class Peers {
 public:
  // One a rank of the job; rank 0, this one, has joined.
  Peers();
  Peer& operator[](int r) { return peers_[static_cast<std::size_t>(r)]; }
  const Peer& operator[](int r) const { return peers_[static_cast<std::size_t>(r)]; }
  int size() const { return static_cast<int>(peers_.size()); }
  // "rank 1 (host pid 1234)", for messages.
  std::string name(int r) const;
  // A kReady: the rank joins with its threads, unless it read other inputs
  // than rank 0 (`inputs` in words: "another scene"), which an IoError refuses.
  void admit(const Message& ready, std::uint64_t fingerprint, const std::string& inputs);
  // `tag` with `bytes` to every rank not lost, one whose kReady is unread too.
  void tell(Tag tag, const std::string& bytes = "");
  // The end of the job: tell(tag, bytes) (kDone, or kQuit with an exit code),
  // then each joined rank's goodbye awaited for at most `limit` seconds, every
  // message that comes meanwhile handed to `onMessage`. A rank without a
  // goodbye (lost, hung) would keep MPI_Finalize waiting: markRankLost().
  void farewell(Tag tag, const std::string& bytes, double limit,
                const std::function<void(const Message&)>& onMessage);

 private:
  std::vector<Peer> peers_;
};

// A worker's first word to rank 0, asking for work: the fingerprint of its
// inputs and its threads.
void joinJob(std::uint64_t fingerprint, unsigned threads);

}  // namespace spp::distributed
