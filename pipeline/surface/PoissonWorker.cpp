#include "PoissonWorker.h"

#include <pcl/conversions.h>
#include <pcl/point_types.h>
#include <pcl/surface/poisson.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>

extern char** environ;

namespace pedis::surface {
namespace {

std::mutex& turn() {
    static std::mutex m;
    return m;
}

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

bool readAll(int fd, void* data, std::size_t n) {
    auto* p = static_cast<char*>(data);
    while (n > 0) {
        const ssize_t r = ::read(fd, p, n);
        if (r <= 0) return false;
        p += r, n -= std::size_t(r);
    }
    return true;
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

// Wire format, native endianness (same machine): int32 depth, float samples, uint64 n, n x 6
// floats; back: uint64 nv, nv x 3 floats, uint64 nt, nt x 3 int32.
bool sendInput(int fd, const PoissonInput& in) {
    const std::int32_t depth = in.depth;
    const std::uint64_t n = in.points.size();
    return writeAll(fd, &depth, 4) && writeAll(fd, &in.samplesPerNode, 4) && writeAll(fd, &n, 8) &&
           writeAll(fd, in.points.data(), n * sizeof(in.points[0]));
}

bool receiveInput(int fd, PoissonInput& in) {
    std::int32_t depth = 0;
    std::uint64_t n = 0;
    if (!readAll(fd, &depth, 4) || !readAll(fd, &in.samplesPerNode, 4) || !readAll(fd, &n, 8) || n > (1ull << 28))
        return false;
    in.depth = depth;
    in.points.resize(n);
    return readAll(fd, in.points.data(), n * sizeof(in.points[0]));
}

bool sendOutput(int fd, const PoissonOutput& out) {
    const std::uint64_t nv = out.vertices.size(), nt = out.triangles.size();
    return writeAll(fd, &nv, 8) && writeAll(fd, out.vertices.data(), nv * 12) && writeAll(fd, &nt, 8) &&
           writeAll(fd, out.triangles.data(), nt * 12);
}

bool receiveOutput(int fd, PoissonOutput& out) {
    std::uint64_t nv = 0, nt = 0;
    if (!readAll(fd, &nv, 8) || nv > (1ull << 28)) return false;
    out.vertices.resize(nv);
    if (!readAll(fd, out.vertices.data(), nv * 12) || !readAll(fd, &nt, 8) || nt > (1ull << 28)) return false;
    out.triangles.resize(nt);
    return readAll(fd, out.triangles.data(), nt * 12);
}

// The worker: runs before main() when the environment asks for it, then exits.
struct WorkerEntry {
    WorkerEntry() {
        if (!std::getenv("PEDIS_POISSON_WORKER")) return;
        PoissonInput in;
        if (!receiveInput(0, in)) ::_exit(3);
        const bool ok = sendOutput(3, reconstruct(in));
        ::_exit(ok ? 0 : 4);
    }
} workerEntry;

std::optional<PoissonOutput> inWorker(const PoissonInput& in) {
    int toChild[2], fromChild[2];
    if (::pipe2(toChild, O_CLOEXEC) != 0) return std::nullopt;
    if (::pipe2(fromChild, O_CLOEXEC) != 0) {
        ::close(toChild[0]), ::close(toChild[1]);
        return std::nullopt;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, toChild[0], 0);
    posix_spawn_file_actions_adddup2(&actions, fromChild[1], 3);
    const int devnull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);  // PCL prints progress
    if (devnull >= 0) posix_spawn_file_actions_adddup2(&actions, devnull, 1);
    std::vector<char*> env;
    static char flag[] = "PEDIS_POISSON_WORKER=1";
    for (char** e = environ; *e; ++e) env.push_back(*e);
    env.push_back(flag);
    env.push_back(nullptr);
    char exe[] = "/proc/self/exe";
    char* argv[] = {exe, nullptr};
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, exe, &actions, nullptr, argv, env.data());
    posix_spawn_file_actions_destroy(&actions);
    if (devnull >= 0) ::close(devnull);
    ::close(toChild[0]);
    ::close(fromChild[1]);
    std::optional<PoissonOutput> out;
    if (rc == 0) {
        PoissonOutput o;
        const bool sent = sendInput(toChild[1], in);
        ::close(toChild[1]);
        if (sent && receiveOutput(fromChild[0], o)) out = std::move(o);
        int status = 0;
        ::waitpid(pid, &status, 0);
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) out.reset();
    } else {
        ::close(toChild[1]);
    }
    ::close(fromChild[0]);
    return out;
}

}  // namespace

PoissonOutput poissonInProcess(const PoissonInput& input) {
    std::lock_guard lock(turn());
    return reconstruct(input);
}

PoissonOutput poissonAnywhere(const PoissonInput& input) {
    {
        std::unique_lock lock(turn(), std::try_to_lock);
        if (lock.owns_lock()) return reconstruct(input);
    }
    if (auto out = inWorker(input)) return *out;
    return poissonInProcess(input);
}

}  // namespace pedis::surface
