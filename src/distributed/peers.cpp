#include "distributed/peers.h"

#include <algorithm>

#include "distributed/wire.h"
#include "output/io_error.h"

namespace spp::distributed {

Peers::Peers() : peers_(static_cast<std::size_t>(distributed::size())) {
  peers_[0].joined = true;
  peers_[0].where = whereAmI();
}

std::string Peers::name(int r) const {
  return "rank " + std::to_string(r) + " (" + (*this)[r].where + ")";
}

void Peers::admit(const Message& ready, std::uint64_t fingerprint, const std::string& inputs) {
  Peer& p = (*this)[ready.source];
  Reader in(ready.bytes);
  const std::uint64_t theirs = in.u64();
  p.threads = static_cast<unsigned>(std::max<std::uint64_t>(1, in.u64()));
  p.where = in.str();
  if (theirs != fingerprint) {
    throw output::IoError(name(ready.source) + " read " + inputs +
                          " than rank 0 (another copy of a file, or another spp): every rank "
                          "must see the same files");
  }
  p.joined = true;
}

void Peers::tell(Tag tag, const std::string& bytes) {
  for (int r = 1; r < size(); ++r) {
    if (!(*this)[r].lost) send(r, tag, bytes);
  }
}

void Peers::farewell(Tag tag, const std::string& bytes, double limit,
                     const std::function<void(const Message&)>& onMessage) {
  tell(tag, bytes);
  const auto start = util::SteadyClock::now();
  auto waiting = [&] {
    for (int r = 1; r < size(); ++r) {
      const Peer& p = (*this)[r];
      if (p.joined && !p.lost && !p.bye) return true;
    }
    return false;
  };
  while (waiting()) {
    const std::optional<Message> m =
        receive(-1, std::chrono::duration<double>(limit - util::secondsSince(start)));
    if (!m) break;
    if (m->tag == kBye) (*this)[m->source].bye = true;
    onMessage(*m);
  }
  for (int r = 1; r < size(); ++r) {
    if (!(*this)[r].bye) markRankLost();
  }
}

void joinJob(std::uint64_t fingerprint, unsigned threads) {
  Writer ready;
  ready.u64(fingerprint).u64(threads).str(whereAmI());
  send(0, kReady, ready.bytes());
  markJobStarted();
}

}  // namespace spp::distributed
