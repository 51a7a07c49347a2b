#include "surface/PoissonWorker.h"

#include <pcl/conversions.h>
#include <pcl/point_types.h>
#include <pcl/surface/poisson.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <mutex>

#include "core/Error.h"

namespace pedis::surface {
namespace {

std::timed_mutex& turn() {
    static std::timed_mutex m;
    return m;
}

// How often a wait (for the turn, for the worker) looks at the cancel.
constexpr int kCancelPollMs = 20;

PoissonOutput reconstruct(const PoissonInput& in) {
    pcl::PointCloud<pcl::PointNormal>::Ptr cloud(new pcl::PointCloud<pcl::PointNormal>);
    for (const auto& p : in.points) {
        pcl::PointNormal q;
        q.x = p[0], q.y = p[1], q.z = p[2], q.normal_x = p[3], q.normal_y = p[4], q.normal_z = p[5];
        cloud->push_back(q);
    }
    pcl::Poisson<pcl::PointNormal> poisson;
    poisson.setInputCloud(cloud);
    poisson.setDepth(in.depth);
    poisson.setSamplesPerNode(in.samplesPerNode);
    poisson.setManifold(true);
    pcl::PolygonMesh result;
    poisson.reconstruct(result);
    pcl::PointCloud<pcl::PointXYZ> verts;
    pcl::fromPCLPointCloud2(result.cloud, verts);
    PoissonOutput out;
    for (const auto& v : verts) out.vertices.push_back({v.x, v.y, v.z});
    for (const auto& poly : result.polygons)
        for (std::size_t k = 1; k + 1 < poly.vertices.size(); ++k)  // fan-triangulate polygons
            out.triangles.push_back({int(poly.vertices[0]), int(poly.vertices[k]), int(poly.vertices[k + 1])});
    return out;
}

// A forked child could in principle block on a lock another thread of the parent held at the
// fork; the parent then gives the worker up after this long (a foot takes 1-3 s here) and
// reconstructs in-process instead of waiting for ever.
constexpr int kWorkerTimeoutMs = 120000;

enum class Read { ok, failed, cancelled };

/// Reads n bytes; gives up when `deadline` (a steady-clock time) passes, stops when the caller
/// cancels (polled every kCancelPollMs while waiting for data).
Read readAll(int fd, void* data, std::size_t n, std::chrono::steady_clock::time_point deadline,
             const core::Progress& progress) {
    auto* p = static_cast<char*>(data);
    while (n > 0) {
        for (;;) {
            if (progress.isCancelled()) return Read::cancelled;
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) return Read::failed;
            pollfd wait{fd, POLLIN, 0};
            const int ready =
                ::poll(&wait, 1, int(std::min<std::int64_t>(left.count(), kCancelPollMs)));
            if (ready > 0) break;
            if (ready < 0 && errno != EINTR) return Read::failed;
        }
        const ssize_t r = ::read(fd, p, n);
        if (r <= 0) return Read::failed;
        p += r, n -= std::size_t(r);
    }
    return Read::ok;
}

bool writeAll(int fd, const void* data, std::size_t n) {
    const auto* p = static_cast<const char*>(data);
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w <= 0) return false;
        p += w, n -= std::size_t(w);
    }
    return true;
}

// Wire format back from the worker, native endianness (same machine): uint64 nv, nv x 3 floats,
// uint64 nt, nt x 3 int32.
bool sendOutput(int fd, const PoissonOutput& out) {
    const std::uint64_t nv = out.vertices.size(), nt = out.triangles.size();
    return writeAll(fd, &nv, 8) && writeAll(fd, out.vertices.data(), nv * 12) && writeAll(fd, &nt, 8) &&
           writeAll(fd, out.triangles.data(), nt * 12);
}

Read receiveOutput(int fd, PoissonOutput& out, const core::Progress& progress) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(kWorkerTimeoutMs);
    std::uint64_t nv = 0, nt = 0;
    if (const Read r = readAll(fd, &nv, 8, deadline, progress); r != Read::ok) return r;
    if (nv > (1ull << 28)) return Read::failed;
    out.vertices.resize(nv);
    if (const Read r = readAll(fd, out.vertices.data(), nv * 12, deadline, progress); r != Read::ok)
        return r;
    if (const Read r = readAll(fd, &nt, 8, deadline, progress); r != Read::ok) return r;
    if (nt > (1ull << 28)) return Read::failed;
    out.triangles.resize(nt);
    return readAll(fd, out.triangles.data(), nt * 12, deadline, progress);
}

// The worker is a fork of this process: it has the input already, and starts in a few ms where
// starting the executable again took 0.5-1 s (loading and relocating its libraries). Only the
// forking thread lives on in the child; it runs the reconstruction (its own copy of PCL's static
// state, reset by the reconstruction), writes the mesh to the pipe and leaves by _exit (no
// destructors, no Qt, no stdio flush). On cancel the worker is killed and reaped, then
// CancelledError thrown.
std::optional<PoissonOutput> inWorker(const PoissonInput& in, const core::Progress& progress) {
    int fromChild[2];
    if (::pipe2(fromChild, O_CLOEXEC) != 0) return std::nullopt;
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fromChild[0]);
        const int devnull = ::open("/dev/null", O_WRONLY);  // PCL may print progress
        if (devnull >= 0) ::dup2(devnull, 1);
        const bool ok = sendOutput(fromChild[1], reconstruct(in));
        ::_exit(ok ? 0 : 4);
    }
    ::close(fromChild[1]);
    std::optional<PoissonOutput> out;
    bool cancelled = false;
    if (pid > 0) {
        PoissonOutput o;
        const Read r = receiveOutput(fromChild[0], o, progress);
        if (r == Read::ok)
            out = std::move(o);
        else
            ::kill(pid, SIGKILL);  // failed, timed out or cancelled: no worker left behind
        cancelled = r == Read::cancelled;
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) out.reset();
    }
    ::close(fromChild[0]);
    if (cancelled) throw CancelledError();
    return out;
}

}  // namespace

PoissonOutput poissonInProcess(const PoissonInput& input, core::Progress& progress) {
    std::unique_lock lock(turn(), std::defer_lock);
    while (!lock.try_lock_for(std::chrono::milliseconds(kCancelPollMs))) progress.throwIfCancelled();
    progress.throwIfCancelled();
    PoissonOutput out = reconstruct(input);  // the one uninterruptible PCL call
    progress.throwIfCancelled();
    return out;
}

PoissonOutput poissonAnywhere(const PoissonInput& input, core::Progress& progress) {
    progress.throwIfCancelled();
    // Nobody can cancel: this process's turn when it is free (no fork). A caller that can cancel
    // gets the worker, which can be stopped.
    if (&progress == &core::Progress::none()) {
        std::unique_lock lock(turn(), std::try_to_lock);
        if (lock.owns_lock()) return reconstruct(input);
    }
    if (auto out = inWorker(input, progress)) return *out;
    return poissonInProcess(input, progress);
}

}  // namespace pedis::surface
