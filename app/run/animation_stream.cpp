#include "app/run/animation_stream.h"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <system_error>
#include <utility>

#include "app/sys/atomic_file.h"
#include "engine/format.h"
#include "render/file_target.h"

namespace rockfrac::app {

namespace fs = std::filesystem;
using namespace animation_detail;

AnimationStream::AnimationStream(fs::path dir, std::vector<std::string> fields, double fps)
    : dir_(std::move(dir)), fields_(std::move(fields)), fps_(fps) {}

std::unique_ptr<AnimationStream> AnimationStream::start(const fs::path& dir,
                                                        const std::vector<std::string>& fields,
                                                        double fps, const std::string& ffmpeg) {
  if (ffmpeg.empty() || fields.empty()) return nullptr;
  std::unique_ptr<AnimationStream> stream(new AnimationStream(dir, fields, fps));
  // the frames as one stream of PNG files (ffmpeg's png_pipe demuxer), the same pixels, the
  // same filter graphs and output options as make_animations' glob of the files
  const std::vector<std::string> input = {"-f",           "png_pipe", "-framerate",
                                          format_number(fps), "-i",       "pipe:0"};
  for (EncodeJob& job : encode_jobs(fields)) {
    auto feed = std::make_unique<Feed>();
    std::string error;
    feed->encoder = start_piped_process(encode_command(ffmpeg, dir, input, job),
                                        dir / "ffmpeg.log", kStreamEncoderNice, error);
    feed->job = std::move(job);
    const bool started = feed->encoder.pid > 0;
    stream->feeds_.push_back(std::move(feed));
    if (!started) return nullptr;  // the destructor stops the encoders already started
  }
  for (const std::unique_ptr<Feed>& feed : stream->feeds_)
    feed->feeder = std::thread([s = stream.get(), f = feed.get()] { s->feed(*f); });
  return stream;
}

AnimationStream::~AnimationStream() {
  if (finished_) return;
  close_feeds(true);
  for (const std::unique_ptr<Feed>& f : feeds_)
    if (f->encoder.pid > 0) wait_process(f->encoder.pid);
  remove_temporaries();
}

void AnimationStream::add(std::size_t field, std::int64_t frame, std::string png) {
  {
    std::lock_guard lock(mutex_);
    if (field >= feeds_.size()) return;
    Feed& f = *feeds_[field];
    if (frame < f.next || f.waiting.count(frame) > 0)
      f.spoiled = true;  // drawn again: the stream no longer matches the files
    else
      f.waiting.emplace(frame, std::move(png));
  }
  changed_.notify_all();
}

bool AnimationStream::encodes(const std::vector<std::string>& fields, double fps) const {
  return fields == fields_ && fps == fps_;
}

void AnimationStream::feed(Feed& f) {
  // an encoder that is gone gives EPIPE instead of a SIGPIPE that would end rockfrac
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, nullptr);
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return closing_ || f.spoiled || f.waiting.count(f.next) > 0; });
    const auto next = f.waiting.find(f.next);
    if (f.spoiled || next == f.waiting.end()) break;  // closing, and nothing more in order
    const std::string png = std::move(next->second);
    f.waiting.erase(next);
    lock.unlock();
    const bool written = write_all(f.encoder.input, png);  // blocks while the encoder is behind
    lock.lock();
    if (!written) {
      f.spoiled = true;
      break;
    }
    ++f.next;
  }
  const int input = std::exchange(f.encoder.input, -1);
  lock.unlock();
  if (input >= 0) close(input);  // the end of the encoder's input: it finishes its files
}

void AnimationStream::begin_closing() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
}

void AnimationStream::close_feeds(bool kill_encoders) {
  begin_closing();
  if (kill_encoders)
    for (const std::unique_ptr<Feed>& f : feeds_)
      if (f->encoder.pid > 0) {
        kill(-f->encoder.pid, SIGKILL);  // its process group: ffmpeg's helpers too
        kill(f->encoder.pid, SIGKILL);   // in case it had not made the group yet
      }
  for (const std::unique_ptr<Feed>& f : feeds_) {
    if (f->feeder.joinable()) f->feeder.join();
    if (f->encoder.input >= 0) close(std::exchange(f->encoder.input, -1));  // never fed
  }
}

void AnimationStream::raise_encoders_priority() const {
  errno = 0;
  const int own = getpriority(PRIO_PROCESS, 0);  // this thread's nice value (Linux: per thread)
  if (own == -1 && errno != 0) return;
  std::error_code ec;
  for (const std::unique_ptr<Feed>& f : feeds_) {
    if (f->encoder.pid <= 0) continue;
    const fs::path tasks = "/proc/" + std::to_string(f->encoder.pid) + "/task";
    for (const fs::directory_entry& task : fs::directory_iterator(tasks, ec)) {
      const int tid = std::atoi(task.path().filename().c_str());
      if (tid > 0) setpriority(PRIO_PROCESS, static_cast<id_t>(tid), own);  // EPERM: stays
    }
  }
}

std::vector<int> AnimationStream::reap(const std::function<bool()>& interrupted) {
  std::vector<pid_t> pids;
  for (const std::unique_ptr<Feed>& f : feeds_) pids.push_back(f->encoder.pid);
  return wait_processes(pids, interrupted);
}

void AnimationStream::remove_temporaries() const {
  std::error_code ec;
  for (const std::unique_ptr<Feed>& f : feeds_)
    for (const Output& out : f->job.outputs) fs::remove(temporary_path(dir_ / out.target), ec);
}

std::optional<AnimationResult> AnimationStream::finish(std::int64_t frames,
                                                      const std::function<bool()>& interrupted) {
  finished_ = true;
  begin_closing();
  raise_encoders_priority();
  // the encoders end once their feeders have closed the pipes; an interrupt kills them, which
  // ends a feeder blocked in a write (EPIPE)
  const std::vector<int> codes = reap(interrupted);
  close_feeds(false);
  const bool stopped = std::find(codes.begin(), codes.end(), process_stopped) != codes.end();
  bool whole = frames >= 2;
  for (std::size_t i = 0; i < feeds_.size(); ++i) {
    const Feed& f = *feeds_[i];
    whole = whole && !f.spoiled && f.next == frames && f.waiting.empty() && codes[i] == 0;
  }
  if (stopped || !whole) {
    remove_temporaries();
    if (!stopped) return std::nullopt;
    AnimationResult result;
    result.interrupted = true;
    return result;
  }
  std::vector<EncodeJob> jobs;
  for (const std::unique_ptr<Feed>& f : feeds_) jobs.push_back(f->job);
  return settle_jobs(dir_, jobs, codes, std::vector<std::string>(jobs.size()));
}

}  // namespace rockfrac::app
