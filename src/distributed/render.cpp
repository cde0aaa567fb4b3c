#include "distributed/render.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <optional>
#include <vector>

#include "distributed/peers.h"
#include "distributed/session.h"
#include "distributed/wire.h"
#include "output/frame_sequence.h"
#include "output/io_error.h"
#include "output/png_reader.h"
#include "output/video_writer.h"
#include "pipeline/frame_timing.h"
#include "pipeline/render_run.h"
#include "scene/resolved_scene.h"
#include "simulation/run.h"
#include "util/elapsed.h"
#include "util/exit_codes.h"
#include "util/stop.h"
#include "util/warn.h"

namespace spp::distributed {
namespace {

namespace fs = std::filesystem;
using Clock = util::SteadyClock;
using util::secondsSince;

struct Range {
  std::int64_t first = 0;
  std::int64_t end = 0;  // one past the last frame
  // Where a rank takes the run up to draw it (rank 0's one pass took it).
  std::optional<simulation::Checkpoint> from;
};

// A checkpoint and a prepass travel with the range: every double as its bits.
void put(Writer& out, const std::vector<double>& v) {
  out.u64(v.size());
  for (const double x : v) out.f64(x);
}

std::vector<double> getDoubles(Reader& in) {
  const std::uint64_t n = in.u64();
  std::vector<double> v;
  for (std::uint64_t i = 0; i < n; ++i) v.push_back(in.f64());
  return v;
}

void put(Writer& out, const simulation::Checkpoint& c) {
  out.f64(c.t);
  put(out, c.y);
  put(out, c.slope);
  out.f64(c.h).i64(c.step).i64(c.sample);
  out.f64(c.lastV[0]).f64(c.lastV[1]).f64(c.lastS[0]).f64(c.lastS[1]);
  out.f64(c.windowStart).i64(c.windowSteps);
}

simulation::Checkpoint getCheckpoint(Reader& in) {
  simulation::Checkpoint c;
  c.t = in.f64();
  c.y = getDoubles(in);
  c.slope = getDoubles(in);
  c.h = in.f64();
  c.step = in.i64();
  c.sample = in.i64();
  c.lastV = {in.f64(), in.f64()};
  c.lastS = {in.f64(), in.f64()};
  c.windowStart = in.f64();
  c.windowSteps = in.i64();
  return c;
}

void put(Writer& out, const pipeline::Prepass& p) {
  out.f64(p.bounds.min.x()).f64(p.bounds.min.y()).f64(p.bounds.max.x()).f64(p.bounds.max.y());
  out.u64(p.phasePath.size());
  for (const frame::Vec2& v : p.phasePath) out.f64(v.x()).f64(v.y());
}

pipeline::Prepass getPrepass(Reader& in) {
  pipeline::Prepass p;
  p.bounds.min.x() = in.f64();
  p.bounds.min.y() = in.f64();
  p.bounds.max.x() = in.f64();
  p.bounds.max.y() = in.f64();
  const std::uint64_t n = in.u64();
  p.phasePath.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, 1u << 20)));
  for (std::uint64_t i = 0; i < n; ++i) {
    const double phi = in.f64();
    p.phasePath.emplace_back(phi, in.f64());
  }
  return p;
}

std::string framesInWords(const Range& r) {
  if (r.end - r.first == 1) return "frame " + std::to_string(r.first);
  return "frames " + std::to_string(r.first) + "-" + std::to_string(r.end - 1);
}

std::uint64_t renderFingerprint(const scene::Scene& scene, const pipeline::RenderOutputs& o) {
  Writer w;
  w.str(scene::resolvedSceneJson(scene)).str(o.directory).str(o.videoPath).str(o.stillPath);
  w.u64(static_cast<std::uint64_t>(o.policy));
  return fingerprint(w.bytes());
}

// Rank 0's side: the sink its render loop draws into (its own range, handed
// to the sinks renderToOutputs made), and the workers' ranges.
class Coordinator : public output::FrameSink {
 public:
  Coordinator(const scene::Scene& scene, std::uint64_t fingerprint, std::string directory,
              std::string video, pipeline::TimeProgress onTime)
      : scene_(scene),
        frames_(pipeline::FrameTiming::of(scene).frames),
        fingerprint_(fingerprint),
        directory_(std::move(directory)),
        video_(std::move(video)),
        onTime_(std::move(onTime)),
        drawings_(static_cast<std::size_t>(size())) {}

  ~Coordinator() override {
    // A failure on the way (a stop, a write error): the workers leave.
    if (started_ && !finished_ && !quitSent_) {
      try {
        quitWorkers(util::kExitFailure);
      } catch (...) {
        // Already failing; the first error is the one reported.
      }
    }
  }

  std::vector<output::FrameSink*> wrap(const std::vector<output::FrameSink*>& sinks) {
    inner_ = sinks;
    return {this};
  }

  // The folder is planned: `resumedAt` frames are there already. Every
  // worker joins (or is given up on) and gets its range, with the
  // checkpoint that rank 0's one pass over the run took for it: as soon as
  // the pass has it, unless the frames need the whole run first (a prepass),
  // which then goes with it.
  void start(std::int64_t resumedAt) {
    markJobStarted();
    started_ = true;
    const std::int64_t first = std::min(resumedAt, frames_);
    const std::int64_t left = frames_ - first;
    std::vector<Range> ranges;
    for (int r = 0; r < size(); ++r)
      ranges.push_back({.first = first + left * r / size(),
                        .end = first + left * (r + 1) / size(),
                        .from = std::nullopt});
    own_ = ranges[0];
    // The last frame kept is drawn again, by rank 0, to check it.
    check_ = resumedAt > 0 ? resumedAt - 1 : -1;
    const auto begin = Clock::now();
    const double limit = silenceLimit(0).count();
    auto joined = [&] {
      for (int r = 1; r < size(); ++r) {
        if (!peers_[r].joined && !peers_[r].lost) return false;
      }
      return true;
    };
    while (!joined()) {
      const std::optional<Message> m =
          receive(-1, std::chrono::duration<double>(limit - secondsSince(begin)));
      if (!m) break;
      handle(*m);
    }
    for (int r = 1; r < size(); ++r) {
      Peer& p = peers_[r];
      if (!p.joined && !p.lost) {
        util::warn(peers_.name(r) + " did not join: the others draw its frames");
        p.lost = true;
      }
    }
    // The pass: a checkpoint for each range that is not empty, rank 0's
    // own where it starts later than frame 0.
    std::vector<std::int64_t> firstFrames;
    std::vector<int> whose;
    const std::int64_t ownFirst = check_ >= 0 ? check_ : own_.first;
    if (ownFirst > 0 && (own_.first < own_.end || check_ >= 0)) {
      firstFrames.push_back(ownFirst);
      whose.push_back(0);
    }
    for (int r = 1; r < size(); ++r) {
      const Range& range = ranges[static_cast<std::size_t>(r)];
      if (range.first < range.end) {
        firstFrames.push_back(range.first);
        whose.push_back(r);
      }
    }
    const bool whole = pipeline::needsPrepass(scene_);
    std::vector<bool> dealt(static_cast<std::size_t>(size()), false);
    auto dealOrKeep = [&](int r) {
      dealt[static_cast<std::size_t>(r)] = true;
      if (peers_[r].joined && !peers_[r].lost) {
        deal(r, ranges[static_cast<std::size_t>(r)]);
      } else {
        pending_.push_back(ranges[static_cast<std::size_t>(r)]);
      }
    };
    auto taken = [&](std::size_t i, const simulation::Checkpoint& c) {
      const int r = whose[i];
      if (r == 0) {
        ownFrom_ = c;
        return;
      }
      ranges[static_cast<std::size_t>(r)].from = c;
      if (!whole) dealOrKeep(r);
    };
    try {
      pass_ = pipeline::sharedPass(scene_, firstFrames, taken, onTime_);
    } catch (const simulation::SimulationFailure&) {
      // Before any frame of rank 0's: every rank's frames go, as they would.
      discard();
      throw;
    }
    for (int r = 1; r < size(); ++r) {
      if (!dealt[static_cast<std::size_t>(r)]) dealOrKeep(r);
    }
  }

  // Where rank 0's render loop starts, and the pass's prepass.
  pipeline::RenderFrom from() const {
    pipeline::RenderFrom f;
    if (ownFrom_) f.checkpoint = &*ownFrom_;
    if (pass_.prepass) {
      f.prepass = &*pass_.prepass;
      f.prepassSeconds = pass_.seconds;
    }
    return f;
  }

  void begin(std::int64_t frames) override {
    for (output::FrameSink* s : inner_) s->begin(frames);
  }
  bool wants(std::int64_t k) const override {
    if (!((k >= own_.first && k < own_.end) || k == check_)) return false;
    return std::any_of(inner_.begin(), inner_.end(),
                       [&](const output::FrameSink* s) { return s->wants(k); });
  }
  void write(std::int64_t k, const std::vector<std::uint8_t>& pixels) override {
    for (output::FrameSink* s : inner_) {
      if (s->wants(k)) s->write(k, pixels);
    }
    service();
  }
  void finish() override {
    for (output::FrameSink* s : inner_) s->finish();
    waitForRanges();
    peers_.farewell(kDone, "", byeLimit(), [&](const Message& m) { handle(m); });
    encodeVideo();
    finished_ = true;
  }
  void discard() override {
    // A numerical failure: every rank's frames go.
    quitWorkers(util::kExitNumerical);
    for (output::FrameSink* s : inner_) s->discard();
    std::error_code error;
    for (std::int64_t k = std::max<std::int64_t>(own_.first, 0); k < frames_; ++k) {
      if (k != check_)
        fs::remove(fs::path(directory_) / output::FrameSequenceWriter::frameName(k), error);
    }
  }

 private:
  // A rank's part of the render, beside what Peer says of it.
  struct Drawing {
    bool hasPrepass = false;  // sent it already
    std::optional<Range> range;
    Clock::time_point lastFrame;
    int framesSeen = 0;
  };

  void deal(int r, const Range& range) {
    Drawing& w = drawings_[static_cast<std::size_t>(r)];
    Writer out;
    out.i64(range.first).i64(range.end).str(directory_);
    out.flag(range.from.has_value());
    if (range.from) put(out, *range.from);
    const bool prepass = pass_.prepass && !w.hasPrepass && range.first < range.end;
    out.flag(prepass);
    if (prepass) put(out, *pass_.prepass);
    send(r, kWork, out.bytes());
    w.hasPrepass = w.hasPrepass || prepass;
    w.range = range;
    peers_[r].heard = Clock::now();
  }

  void lose(int r, const std::string& why) {
    Drawing& w = drawings_[static_cast<std::size_t>(r)];
    peers_[r].lost = true;
    std::string text = peers_.name(r) + " " + why;
    if (w.range) {
      text += "; its " + framesInWords(*w.range) + " are dealt again";
      pending_.push_back(*w.range);
      lostWhile_ += (lostWhile_.empty() ? "" : "; ") + peers_.name(r) + " " + why + " with " +
                    framesInWords(*w.range) + " to draw";
      w.range.reset();
    }
    util::warn(text);
  }

  void handle(const Message& m) {
    Drawing& w = drawings_[static_cast<std::size_t>(m.source)];
    peers_[m.source].heard = Clock::now();
    Reader in(m.bytes);
    switch (m.tag) {
      case kReady:
        // Its threads go unused: a render loop takes what the renderer takes.
        peers_.admit(m, fingerprint_, "another scene");
        peers_[m.source].lost = false;
        break;
      case kResult: {
        const double gap = secondsSince(w.lastFrame);
        if (w.range && w.framesSeen++ > 0) longest_ = std::max(longest_, gap);
        w.lastFrame = Clock::now();
        break;
      }
      case kFinished:
        w.range.reset();
        w.framesSeen = 0;
        break;
      case kFailed: {
        const bool numerical = in.flag();
        const std::string why = in.str();
        // A numerical failure is rank 0's too (it integrates the whole run):
        // its render loop will throw it and discard every frame.
        if (numerical) {
          w.range.reset();
        } else {
          lose(m.source, "failed: " + why);
        }
        break;
      }
      default:
        break;  // a goodbye: Peers::farewell reads it
    }
  }

  void service() {
    while (const std::optional<Message> m = poll()) handle(*m);
    const double limit = silenceLimit(longest_).count();
    for (int r = 1; r < size(); ++r) {
      const Peer& p = peers_[r];
      if (!p.lost && drawings_[static_cast<std::size_t>(r)].range &&
          secondsSince(p.heard) > limit) {
        char text[64];
        std::snprintf(text, sizeof text, "was silent for %.0f s", secondsSince(p.heard));
        lose(r, text);
      }
    }
    // A range dealt again goes to a worker that has finished its own.
    for (int r = 1; r < size() && !pending_.empty(); ++r) {
      if (peers_[r].joined && !peers_[r].lost && !drawings_[static_cast<std::size_t>(r)].range) {
        deal(r, pending_.front());
        pending_.pop_front();
      }
    }
  }

  void waitForRanges() {
    while (true) {
      util::throwIfStopped();
      service();
      bool drawing = false, alive = false;
      for (int r = 1; r < size(); ++r) {
        const Peer& p = peers_[r];
        drawing = drawing || (!p.lost && drawings_[static_cast<std::size_t>(r)].range);
        alive = alive || (p.joined && !p.lost);
      }
      if (!drawing && pending_.empty()) return;
      if (!alive) {
        std::string missing;
        for (const Range& r : pending_) missing += (missing.empty() ? "" : ", ") + framesInWords(r);
        throw output::IoError(missing + " not drawn: " + lostWhile_ + ", and no rank is left to " +
                              "draw them");
      }
      // Woken by the next message; a stop is seen within kStopLatency.
      if (const std::optional<Message> m = receive(-1, kStopLatency)) handle(*m);
    }
  }

  // A worker told to leave says goodbye once its frames are on disk (or
  // removed): only then may rank 0 encode or remove them.
  void quitWorkers(int code) {
    quitSent_ = true;
    Writer out;
    out.i64(code);
    peers_.farewell(kQuit, out.bytes(), byeLimit(), [&](const Message& m) { handle(m); });
  }

  double byeLimit() const { return std::min(30.0, silenceLimit(longest_).count()); }

  static constexpr std::chrono::milliseconds kStopLatency{250};

  // From the frames on disk, in order: the video one process would pipe.
  void encodeVideo() {
    if (video_.empty()) return;
    const scene::RenderSettings& r = scene_.render;
    // x264 and VP9 share a frame among as many threads as the process has
    // cores, and their bytes depend on that count.
    takeWholeNode();
    output::VideoWriter video(video_, *output::videoFormatOf(video_), r.width, r.height, r.fps);
    std::vector<std::uint8_t> bottomUp;
    for (std::int64_t k = 0; k < frames_; ++k) {
      util::throwIfStopped();
      const output::Image image = output::readPng(
          (fs::path(directory_) / output::FrameSequenceWriter::frameName(k)).string());
      if (image.width != r.width || image.height != r.height)
        throw output::IoError("frame " + std::to_string(k) + " in " + directory_ +
                              " is not the scene's size");
      const std::size_t row = static_cast<std::size_t>(image.width) * 4;
      bottomUp.resize(row * static_cast<std::size_t>(image.height));
      for (int y = 0; y < image.height; ++y) {
        std::copy_n(image.rgba.begin() + static_cast<std::ptrdiff_t>(row * y), row,
                    bottomUp.begin() + static_cast<std::ptrdiff_t>(row * (image.height - 1 - y)));
      }
      video.write(k, bottomUp);
    }
    video.finish();
  }

  const scene::Scene& scene_;
  std::int64_t frames_;
  std::uint64_t fingerprint_;
  std::string directory_;
  std::string video_;
  pipeline::TimeProgress onTime_;
  pipeline::SharedPass pass_;
  std::optional<simulation::Checkpoint> ownFrom_;
  std::vector<output::FrameSink*> inner_;
  Peers peers_;
  std::vector<Drawing> drawings_;  // a rank's, by its number
  std::deque<Range> pending_;
  std::string lostWhile_;
  Range own_;
  std::int64_t check_ = -1;
  double longest_ = 0;
  bool started_ = false, finished_ = false, quitSent_ = false;
};

// Rank 0 learns that a range is on disk: it may encode it, or deal this rank
// another.
void reportDrawn(const Range& range) {
  Writer out;
  out.i64(range.first).i64(range.end);
  send(0, kFinished, out.bytes());
}

// A worker's sink: its range into the shared folder, each frame reported.
// Once the range is drawn, or rank 0 says to leave, it takes no more frames.
// A sink cannot end the render loop but by throwing, so the loop runs the
// rest of the run out without drawing, as rank 0's own loop does after its
// range (about 15 us a time unit); rank 0 hears of the range at its last frame.
class RangeSink : public output::FrameSink {
 public:
  RangeSink(output::FrameSequenceWriter& frames, Range range) : frames_(frames), range_(range) {}

  void begin(std::int64_t n) override { frames_.begin(n); }
  bool wants(std::int64_t k) const override {
    return !over_ && k >= range_.first && k < range_.end;
  }
  void write(std::int64_t k, const std::vector<std::uint8_t>& pixels) override {
    frames_.write(k, pixels);
    Writer out;
    out.i64(k);
    send(0, kResult, out.bytes());
    while (const std::optional<Message> m = poll(0)) {
      if (m->tag != kQuit) continue;
      Reader in(m->bytes);
      quit_ = static_cast<int>(in.i64());
      // A numerical failure makes every frame worthless; after a stop or a
      // write error the whole frames stay, for --resume.
      if (*quit_ == util::kExitNumerical) {
        frames_.discard();
      } else {
        frames_.finish();
      }
      over_ = true;
      return;
    }
    if (k + 1 == range_.end) finish();
  }
  void finish() override {
    if (over_) return;
    frames_.finish();
    reportDrawn(range_);
    over_ = true;
  }
  // Past the range its frames are rank 0's to keep or remove.
  void discard() override {
    if (!over_) frames_.discard();
  }
  // Drawn, or rank 0 said to leave.
  bool over() const { return over_; }
  // The exit code rank 0 sent, if it said to leave.
  std::optional<int> quit() const { return quit_; }

 private:
  output::FrameSequenceWriter& frames_;
  Range range_;
  bool over_ = false;
  std::optional<int> quit_;
};

// From the range's checkpoint (without one, from t = 0), with the prepass
// rank 0 sent (without one, the loop makes its own where the scene needs it).
// Returns the exit code rank 0 sent, if it said to leave meanwhile.
std::optional<int> drawRange(const scene::Scene& scene, const std::string& directory,
                             const Range& range, const std::optional<pipeline::Prepass>& prepass) {
  if (range.first >= range.end) {
    reportDrawn(range);
    return std::nullopt;
  }
  const scene::RenderSettings& r = scene.render;
  output::FrameSequenceWriter frames(directory, r.width, r.height, r.pngLevel, range.first);
  RangeSink sink(frames, range);
  pipeline::RenderFrom from;
  if (range.from) from.checkpoint = &*range.from;
  if (prepass) from.prepass = &*prepass;
  try {
    pipeline::renderScene(scene, {&sink}, {}, {}, from);
  } catch (const simulation::SimulationFailure&) {
    // Past its range, or after rank 0 said to leave, the rest of the run is
    // rank 0's: its own loop meets the same failure and tells every rank.
    if (!sink.over()) throw;
  }
  return sink.quit();
}

// A worker's ranges, until rank 0 says the job is done: the exit code.
int drawRanges(const scene::Scene& scene) {
  std::optional<pipeline::Prepass> prepass;  // kept for a range dealt again
  while (true) {
    const Message m = *receive(0);
    Reader in(m.bytes);
    if (m.tag == kDone || m.tag == kQuit) {
      send(0, kBye, "");
      return m.tag == kDone ? util::kExitOk : static_cast<int>(in.i64());
    }
    if (m.tag != kWork) continue;
    injectFaultOnWork();
    Range range;
    range.first = in.i64();
    range.end = in.i64();
    const std::string directory = in.str();
    try {
      if (in.flag()) range.from = getCheckpoint(in);
      if (in.flag()) prepass = getPrepass(in);
      if (const std::optional<int> quit = drawRange(scene, directory, range, prepass)) {
        send(0, kBye, "");
        return *quit;
      }
    } catch (const util::Stopped&) {
      throw;
    } catch (const std::exception& e) {
      const bool numerical = dynamic_cast<const simulation::SimulationFailure*>(&e) != nullptr;
      Writer out;
      out.flag(numerical).str(e.what());
      send(0, kFailed, out.bytes());
      if (!numerical) {
        // Rank 0 deals its frames again: the job's exit code is rank 0's.
        workerLog(std::string(e.what()) + " (rank 0 deals its frames again)");
        return util::kExitOk;
      }
      // Rank 0 meets the same failure and tells every rank to leave.
    }
  }
}

[[noreturn]] void serveRender(const scene::Scene& scene, std::uint64_t fingerprint) {
  joinJob(fingerprint, 1);
  leave(drawRanges(scene));
}

}  // namespace

pipeline::RenderReport render(const scene::Scene& scene, const pipeline::RenderOutputs& given,
                              const pipeline::FrameProgress& onFrame,
                              const std::function<void(const pipeline::RenderStart&)>& started,
                              const pipeline::TimeProgress& onTime) {
  pipeline::RenderOutputs outputs = given;
  if (!outputs.stillPath.empty()) {
    // One frame: nothing to share.
    if (!isRoot()) leave(util::kExitOk);
    markJobStarted();
    return pipeline::renderToOutputs(scene, outputs, onFrame, started, onTime);
  }
  const std::uint64_t fp = renderFingerprint(scene, outputs);
  if (!isRoot()) serveRender(scene, fp);

  const std::string video = outputs.videoPath;
  if (!video.empty()) {
    // Checked before any work, as renderToOutputs would; encoded at the end.
    output::checkVideoTarget(video);
    outputs.videoPath.clear();
  }
  const bool temporary = outputs.directory.empty();
  if (temporary) {
    outputs.directory = video + ".spp-frames";
    outputs.policy = pipeline::FolderPolicy::kForce;
  }
  Coordinator coordinator(scene, fp, outputs.directory, video, onTime);
  outputs.wrapSinks = [&](const std::vector<output::FrameSink*>& sinks) {
    return coordinator.wrap(sinks);
  };
  outputs.from = [&] { return coordinator.from(); };
  auto begin = [&](const pipeline::RenderStart& s) {
    coordinator.start(s.resumedAt);
    if (started) started(s);
  };
  try {
    pipeline::RenderReport report =
        pipeline::renderToOutputs(scene, outputs, onFrame, begin, onTime);
    if (temporary) fs::remove_all(outputs.directory);
    return report;
  } catch (...) {
    std::error_code error;
    if (temporary) fs::remove_all(outputs.directory, error);
    throw;
  }
}

}  // namespace spp::distributed
