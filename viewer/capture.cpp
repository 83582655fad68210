#include "capture.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <cstdio>
#include <string>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "png_writer.h"

extern char** environ;

namespace ts::viewer {
namespace {

namespace fs = std::filesystem;

std::string Numbered(const char* stem, int n, int digits) {
  std::string number = std::to_string(n);
  if (static_cast<int>(number.size()) < digits) number.insert(0, digits - number.size(), '0');
  return std::string(stem) + number + ".png";
}

class PngSequence : public FrameSink {
 public:
  explicit PngSequence(fs::path folder) : folder_(std::move(folder)) {}
  Status Write(const render::Image& image) override {
    TS_RETURN_IF_ERROR(WritePng(image, folder_ / Numbered("frame-", frames_, 6)));
    ++frames_;
    return Status::Ok();
  }
  Status Finish() override { return Status::Ok(); }
  int frames() const override { return frames_; }

 private:
  fs::path folder_;
  int frames_ = 0;
};

class FfmpegPipe : public FrameSink {
 public:
  FfmpegPipe(fs::path out, pid_t pid, int fd) : out_(std::move(out)), pid_(pid), fd_(fd) {}
  ~FfmpegPipe() override { (void)Finish(); }

  Status Write(const render::Image& image) override {
    if (fd_ < 0) return Status::IoError(out_.string() + ": the recording is finished");
    const std::uint8_t* p = image.rgba.data();
    std::size_t left = image.rgba.size();
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        Status finished = Finish();
        return Status::IoError(out_.string() + ": ffmpeg stopped taking frames" +
                               (finished.ok() ? std::string() : " (" + finished.message() + ")"));
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    ++frames_;
    return Status::Ok();
  }

  Status Finish() override {
    if (fd_ < 0) return finish_status_;
    ::close(fd_);
    fd_ = -1;
    int wstatus = 0;
    while (::waitpid(pid_, &wstatus, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(wstatus) || WEXITSTATUS(wstatus) != 0) {
      finish_status_ = Status::IoError(out_.string() + ": ffmpeg failed (exit status " +
                                       std::to_string(WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1) + ")");
    }
    return finish_status_;
  }
  int frames() const override { return frames_; }

 private:
  fs::path out_;
  pid_t pid_;
  int fd_;
  int frames_ = 0;
  Status finish_status_;
};

Result<std::unique_ptr<FrameSink>> OpenFfmpeg(const fs::path& out, int width, int height, double fps) {
  if (width % 2 != 0 || height % 2 != 0) {
    return Status::InvalidArgument(out.string() + ": an MP4 needs an even width and height, not " +
                                   std::to_string(width) + "x" + std::to_string(height));
  }
  std::error_code ec;
  if (out.has_parent_path()) fs::create_directories(out.parent_path(), ec);
  if (ec) return Status::IoError(out.parent_path().string() + ": " + ec.message());
  std::signal(SIGPIPE, SIG_IGN);
  int fds[2];
  if (::pipe(fds) != 0) return Status::IoError("cannot make a pipe for ffmpeg");
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  std::vector<std::string> args = {"ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                   "-pix_fmt", "rgba", "-s", size, "-r", rate, "-i", "-", "-an", "-c:v",
                                   "libx264", "-preset", "veryfast", "-pix_fmt", "yuv420p", out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    return Status::IoError(out.string() + ": cannot start ffmpeg (" + std::string(std::strerror(spawned)) +
                           "); install it or record to a folder of PNGs");
  }
  return std::unique_ptr<FrameSink>(new FfmpegPipe(out, pid, fds[1]));
}

}  // namespace

Result<std::unique_ptr<FrameSink>> OpenFrameSink(const fs::path& out, int width, int height, double fps) {
  if (out.extension() == ".mp4") return OpenFfmpeg(out, width, height, fps);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return Status::IoError(out.string() + ": " + ec.message());
  return std::unique_ptr<FrameSink>(new PngSequence(out));
}

Result<fs::path> WriteScreenshot(const render::Image& image, const fs::path& folder) {
  for (int n = 1; n < 10000; ++n) {
    fs::path path = folder / Numbered("screenshot-", n, 4);
    std::error_code ec;
    if (fs::exists(path, ec)) continue;
    TS_RETURN_IF_ERROR(WritePng(image, path));
    return path;
  }
  return Status::IoError(folder.string() + ": 9999 screenshots already there");
}

}  // namespace ts::viewer
