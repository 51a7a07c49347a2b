// Benchmark (not a test; issue 18 part 5): the peak memory of pedis-cli on its largest accepted
// cloud input. The limit is 50 M points per cloud (core/Limits.h); a 50 M-point binary PLY is
// 600 MB, so by default the benchmark reads proxies of 1, 2, 5 and 10 M points, prints each
// peak (ru_maxrss of the child, from wait4) and the straight line through them extrapolated to
// 50 M. `--points N` (repeatable) measures other sizes, e.g. --points 50000000 for the real
// bound (about 600 MB of temporary disk).
//
//   build/tests/bench_peak_memory [--points N]... [--keep DIR]
//
// What is measured: `pedis-cli reconstruct --cloud FILE --out DIR` on a binary little-endian
// PLY of float x y z, every point 20 mm below the platform (y = -20 mm, spread over a 300 mm
// square): the file is read in full and split into feet, then refused ("no foot found"), so the
// figure is the reader's and the split's share, not registration's or Poisson's (which work on
// voxel-downsampled clouds). Nothing is asserted: the figures depend on the machine.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QStringList>
#include <QTemporaryDir>
#include <cstdint>
#include <cstdio>
#include <algorithm>
#include <cstring>
#include <vector>

extern char** environ;

namespace {

/// Writes a binary PLY of `n` points below the platform; false when the disk is full.
bool writeCloud(const QString& path, std::uint64_t n) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return false;
    const QByteArray header = "ply\nformat binary_little_endian 1.0\nelement vertex " + QByteArray::number(qulonglong(n)) +
                              "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    if (f.write(header) != header.size()) return false;
    std::vector<float> chunk;
    std::uint32_t state = 1;
    const auto next = [&] { return float((state = state * 1664525u + 1013904223u) >> 8) / float(1 << 24); };
    for (std::uint64_t done = 0; done < n;) {
        const std::uint64_t m = std::min<std::uint64_t>(n - done, 1 << 20);
        chunk.resize(3 * m);
        for (std::uint64_t i = 0; i < m; ++i) {
            chunk[3 * i] = 300.f * next() - 150.f;
            chunk[3 * i + 1] = -20.f;
            chunk[3 * i + 2] = 300.f * next() - 150.f;
        }
        const qint64 bytes = qint64(chunk.size() * sizeof(float));
        if (f.write(reinterpret_cast<const char*>(chunk.data()), bytes) != bytes) return false;
        done += m;
    }
    return f.flush();
}

struct Peak {
    double maxRss_MB = -1, seconds = 0;
    int exitCode = -1;
};

/// Runs pedis-cli with `args`; its own peak resident set (wait4's rusage of that child).
Peak measure(const QStringList& args) {
    std::vector<QByteArray> storage{QByteArray(PEDIS_CLI)};
    for (const QString& a : args) storage.push_back(QFile::encodeName(a));
    std::vector<char*> argv;
    for (QByteArray& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);  // the stage log
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    QElapsedTimer timer;
    timer.start();
    pid_t pid = 0;
    Peak out;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) return out;
    posix_spawn_file_actions_destroy(&actions);
    int status = 0;
    struct rusage ru {};
    if (wait4(pid, &status, 0, &ru) != pid) return out;
    out.seconds = timer.elapsed() / 1000.0;
    out.maxRss_MB = double(ru.ru_maxrss) / 1024.0;  // kB on Linux
    out.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    std::vector<std::uint64_t> sizes;
    QString keep;
    const QStringList args = app.arguments();
    for (int i = 1; i < args.size(); ++i) {
        if (args[i] == "--points" && i + 1 < args.size()) sizes.push_back(args[++i].toULongLong());
        else if (args[i] == "--keep" && i + 1 < args.size()) keep = args[++i];
        else {
            std::fprintf(stderr, "usage: bench_peak_memory [--points N]... [--keep DIR]\n");
            return 2;
        }
    }
    if (sizes.empty()) sizes = {1'000'000, 2'000'000, 5'000'000, 10'000'000};
    QTemporaryDir tmp;
    const QString dir = keep.isEmpty() ? tmp.path() : keep;
    QDir().mkpath(dir);
    std::printf("pedis-cli reconstruct, one binary PLY cloud below the platform (read, split, refused)\n");
    std::printf("%12s %10s %12s %9s %5s\n", "points", "file MB", "peak RSS MB", "time s", "exit");
    std::vector<std::pair<double, double>> fit;  // (points, MB)
    const Peak idle = measure({"version"});
    for (const std::uint64_t n : sizes) {
        const QString cloud = QDir(dir).filePath(QStringLiteral("cloud_%1.ply").arg(qulonglong(n)));
        if (!writeCloud(cloud, n)) {
            std::printf("%12llu  cannot write %s (disk full?)\n", static_cast<unsigned long long>(n), qPrintable(cloud));
            continue;
        }
        const Peak p = measure({"reconstruct", "--cloud", cloud, "--out", QDir(dir).filePath("out")});
        std::printf("%12llu %10.0f %12.0f %9.1f %5d\n", static_cast<unsigned long long>(n),
                    double(QFile(cloud).size()) / 1e6, p.maxRss_MB, p.seconds, p.exitCode);
        if (p.maxRss_MB > 0) fit.emplace_back(double(n), p.maxRss_MB);
        QFile::remove(cloud);
    }
    std::printf("pedis-cli version (no input): %.0f MB\n", idle.maxRss_MB);
    if (fit.size() >= 2) {
        // Least squares MB = a + b * points.
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (const auto& [x, y] : fit) sx += x, sy += y, sxx += x * x, sxy += x * y;
        const double k = double(fit.size()), b = (k * sxy - sx * sy) / (k * sxx - sx * sx), a = (sy - b * sx) / k;
        std::printf("fit: %.0f MB + %.1f bytes per point; at the 50 M-point limit: %.0f MB (extrapolated)\n", a,
                    b * 1024 * 1024, a + b * 50e6);
    }
    return 0;
}
