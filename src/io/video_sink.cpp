#include "io/video_sink.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/output_location.h"
#include "io/animation_sink.h"
#include "io/y4m.h"

extern char** environ;

namespace vkmorph {
namespace {

// Runs `args` with standard input `in` and output and errors to `out` (-1: /dev/null); the child's id, or -1
// with errno set.
pid_t spawn(const std::vector<std::string>& args, int in, const char* out) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (in >= 0)
        posix_spawn_file_actions_adddup2(&actions, in, 0);
    else
        posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, out ? out : "/dev/null", O_WRONLY | O_CREAT | O_TRUNC, 0600);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = -1;
    int error = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) {
        errno = error;
        return -1;
    }
    return pid;
}

// The exit status of a child, or -1 when it did not exit (killed by a signal).
int waitFor(pid_t pid) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

VideoSink::VideoSink(std::filesystem::path path, VideoContainer container, std::uint32_t frameCount,
                     std::uint32_t width, std::uint32_t height, double fps, std::string program)
    : path_(std::move(path)), container_(container), frameCount_(frameCount), width_(width), height_(height),
      fps_(fps), program_(std::move(program)) {
    const std::string kind = container_ == VideoContainer::Mp4 ? "mp4" : "webm";
    pid_t pid = spawn({program_, "-hide_banner", "-loglevel", "error", "-version"}, -1, nullptr);
    if (pid < 0)
        throw Error(ErrorKind::Input, path_.string() + ": " + kind + " files are made by the program " + program_ +
                                          ", which cannot be run: " + std::strerror(errno) +
                                          " (install ffmpeg, e.g. apt install ffmpeg, or write PNG frames, WebP or GIF)");
    if (waitFor(pid) != 0)
        throw Error(ErrorKind::Input, path_.string() + ": " + program_ + " -version failed: is it ffmpeg?");
}

VideoSink::~VideoSink() {
    stop();
    if (!temporary_.empty()) std::remove(temporary_.c_str());
    if (!log_.empty()) std::remove(log_.c_str());
}

void VideoSink::stop() {
    if (input_ >= 0) ::close(input_);
    input_ = -1;
    if (child_ > 0) {
        ::kill(child_, SIGTERM);
        waitFor(child_);
    }
    child_ = -1;
}

std::string VideoSink::log() const {
    std::ifstream in(log_);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    if (s.size() > 2000) s = "..." + s.substr(s.size() - 2000);
    return s;
}

void VideoSink::fail(const std::string& what) {
    std::string messages = log_.empty() ? "" : log();
    stop();
    throw Error(ErrorKind::Runtime, path_.string() + ": " + what + (messages.empty() ? "" : ": " + program_ + " says: " + messages));
}

void VideoSink::start() {
    createOutputDirectory(path_.parent_path());
    const bool mp4 = container_ == VideoContainer::Mp4;
    temporary_ = temporaryPath(path_, mp4 ? ".mp4" : ".webm");
    log_ = temporaryPath(path_, ".log");
    FrameRate rate = frameRateRatio(fps_);
    std::vector<std::string> args = {
        program_, "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
        "-f", "rawvideo", "-pix_fmt", "rgba", "-video_size", std::to_string(width_) + "x" + std::to_string(height_),
        "-framerate", std::to_string(rate.numerator) + "/" + std::to_string(rate.denominator), "-i", "pipe:0",
        // yuv420p halves the chroma: even sizes, the odd row or column padded.
        "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p"};
    if (mp4) {
        for (const char* a : {"-c:v", "libx264", "-preset", "fast", "-crf", "18", "-movflags", "+faststart", "-f", "mp4"})
            args.push_back(a);
    } else {
        for (const char* a : {"-c:v", "libvpx-vp9", "-crf", "30", "-b:v", "0", "-deadline", "good", "-cpu-used", "5",
                              "-row-mt", "1", "-f", "webm"})
            args.push_back(a);
    }
    args.push_back(temporary_.string());
    // A socket rather than a pipe: a send() to an ffmpeg that has quit fails with EPIPE instead of raising SIGPIPE
    // in the application.
    int ends[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
        throw Error(ErrorKind::Runtime, path_.string() + ": cannot make the input for ffmpeg: " + std::strerror(errno));
    child_ = spawn(args, ends[1], log_.c_str());
    int spawnError = errno;
    ::close(ends[1]);
    input_ = ends[0];
    if (child_ < 0) fail(std::string("cannot start ") + program_ + ": " + std::strerror(spawnError));
    ::shutdown(input_, SHUT_RD);
}

void VideoSink::write(std::uint32_t index, const RgbaImage& frame) {
    checkInOrder(index, written_, path_.string());
    if (child_ < 0) start();
    const std::uint8_t* bytes = frame.pixels.data();
    std::size_t left = frame.pixels.size();
    while (left > 0) {
        ssize_t sent = ::send(input_, bytes, left, MSG_NOSIGNAL);
        if (sent < 0 && errno == EINTR) continue;
        if (sent < 0) fail("cannot send frame " + std::to_string(index) + " to " + program_ + ": " + std::strerror(errno));
        bytes += sent;
        left -= std::size_t(sent);
    }
    ++written_;
}

void VideoSink::finish() {
    if (child_ < 0) start();
    ::close(input_);
    input_ = -1;
    int status = waitFor(child_);
    child_ = -1;
    if (status != 0) fail(program_ + " failed" + (status > 0 ? " (exit status " + std::to_string(status) + ")" : ""));
    if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
        throw Error(ErrorKind::Runtime, path_.string() + ": cannot rename the finished file into place: " +
                                            std::strerror(errno));
    temporary_.clear();
}

std::string VideoSink::describe() const {
    return path_.string() + (container_ == VideoContainer::Mp4 ? " (H.264" : " (VP9") + " video by " + program_ +
           ", " + describeFrames(frameCount_, width_, height_, fps_) + ")";
}

} // namespace vkmorph
