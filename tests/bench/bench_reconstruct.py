#!/usr/bin/python3
"""Benchmark (not a test): `pedis-cli reconstruct` on clouds from another rig, against a plain
Open3D script on the same files, in the same run (real-captures issue, speed: Pedis at most 0.5x
the Open3D time).

Input: the simulated 8-view D435 turntable capture (`simulate foot-rgbd --realism d435
--export-clouds DIR`): one Open3D-style double PLY in metres per view (camera frame) with its
nominal 4x4 pose T_world_view (metres), 30-45 k points each.

Pedis: from the files to both feet measured (`reconstruct --units auto`), wall time of the
process. Open3D 0.16 (Debian python3-open3d), from the same files to both feet meshed: read,
transform by the nominal poses, floor by RANSAC (segment_plane) and removed, voxel 2 mm, normals,
point-to-plane ICP of every view to the growing model (10 mm then 3 mm), the two largest DBSCAN
clusters as the feet, Poisson depth 8 per foot. Open3D has no foot measurement: its time stops at
the meshes (in Pedis's favour for Open3D). Accuracy of Pedis against ground_truth.json.

Usage: tests/bench/bench_reconstruct.py [--cli build/app/pedis-cli] [--seed 1] [--work DIR]
Needs /usr/bin/python3 with python3-open3d and python3-numpy (Debian).
"""
import argparse, glob, json, os, subprocess, sys, tempfile, time

import numpy as np
import open3d as o3d

KEYS = ["foot_length", "foot_width", "ball_girth", "instep_girth", "short_heel_girth",
        "metatarsus_height", "tarsus_height", "talus_height"]


def cli(args, exe):
    r = subprocess.run([exe] + args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("pedis-cli %s failed: %s" % (" ".join(args), r.stderr.strip()[-600:]))
    return r.stdout


def read_pose(path):
    return np.array([float(w) for w in open(path).read().replace(",", " ").split()]).reshape(4, 4)


def open3d_reconstruct(views):
    """views: [(ply, pose)] in metres. Returns the two foot meshes (metres)."""
    clouds = []
    for ply, pose in views:
        c = o3d.io.read_point_cloud(ply)
        c.transform(read_pose(pose))
        clouds.append(c)
    merged_all = o3d.geometry.PointCloud()
    for c in clouds:
        merged_all += c
    plane, _ = merged_all.voxel_down_sample(0.004).segment_plane(0.004, 3, 500)
    a, b, cc, d = plane
    n = np.array([a, b, cc])
    if n[1] < 0:
        n, d = -n, -d
    down = []
    for c in clouds:
        p = np.asarray(c.points)
        keep = (p @ n + d) > 0.0015
        c = c.select_by_index(np.nonzero(keep)[0]).voxel_down_sample(0.002)
        c.estimate_normals(o3d.geometry.KDTreeSearchParamRadius(0.006))
        down.append(c)
    est = o3d.pipelines.registration.TransformationEstimationPointToPlane()
    model = o3d.geometry.PointCloud(down[0])
    for c in down[1:]:
        T = np.eye(4)
        for dist, it in ((0.010, 10), (0.003, 50)):
            T = o3d.pipelines.registration.registration_icp(
                c, model, dist, T, est,
                o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=it)).transformation
        model += o3d.geometry.PointCloud(c).transform(T)
    model = model.voxel_down_sample(0.0015)
    labels = np.array(model.cluster_dbscan(eps=0.006, min_points=10))
    sizes = sorted(((int((labels == k).sum()), k) for k in set(labels) if k >= 0), reverse=True)
    meshes = []
    for _, k in sizes[:2]:
        foot = model.select_by_index(np.nonzero(labels == k)[0])
        foot.estimate_normals(o3d.geometry.KDTreeSearchParamRadius(0.006))
        foot.orient_normals_consistent_tangent_plane(10)
        mesh, _ = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(foot, depth=8, n_threads=1)
        meshes.append(mesh)
    return meshes


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", default=os.path.join(os.path.dirname(__file__), "../../build/app/pedis-cli"))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work", default=None)
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="pedis-bench-reconstruct-")
    session, clouds, out = (os.path.join(work, d) for d in ("session", "clouds", "pedis"))
    if not os.path.exists(os.path.join(session, "session.json")):
        cli(["simulate", "foot-rgbd", "--realism", "d435", "--out", session, "--seed", str(a.seed),
             "--export-clouds", clouds], a.cli)
    truth = json.load(open(os.path.join(session, "ground_truth.json")))
    plys = sorted(glob.glob(os.path.join(clouds, "view_*.ply")))
    views = [(p, p[:-len(".ply")] + ".pose.txt") for p in plys]
    points = [len(o3d.io.read_point_cloud(p).points) for p, _ in views]
    print("Pedis %s, seed %d, %d views of %d-%d points, %d cores" % (
        cli(["--version"], a.cli).strip(), a.seed, len(views), min(points), max(points), os.cpu_count()))

    args = ["reconstruct", "--units", "auto", "--out", out]
    for p, pose in views:
        args += ["--cloud", p + "," + pose]
    t = time.perf_counter()
    cli(args, a.cli)
    pedis_s = time.perf_counter() - t
    m = json.load(open(os.path.join(out, "measurements.json")))

    t = time.perf_counter()
    meshes = open3d_reconstruct(views)
    o3d_s = time.perf_counter() - t

    print("\nPedis against the phantom (error in mm):")
    print("  %-20s %9s %9s" % ("", "left", "right"))
    for k in KEYS:
        print("  %-20s %+9.2f %+9.2f" % (k, *(m[f][k] - truth[f][k] for f in ("left", "right"))))
    print("\nFrom files to both feet: Pedis %.2f s (measured), Open3D %s %.2f s (meshed, %d feet); "
          "ratio Pedis/Open3D %.2f (target: at most 0.5)"
          % (pedis_s, o3d.__version__, o3d_s, len(meshes), pedis_s / o3d_s))


if __name__ == "__main__":
    main()
