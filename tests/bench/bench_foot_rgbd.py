#!/usr/bin/python3
"""Benchmark (not a test): the RGB-D foot pipeline from the averaged frames to both feet
measured, Pedis against Open3D 0.16 on the same input, in the same run.

Pedis: `pedis-cli run foot` on a simulated capture; its time is the critical path from the end
of the frame averaging ("capture") to the last foot measured, read from measurements.json's
timeline. Open3D (Debian python3-open3d): the same band-passed, reflection-filtered,
calibrated camera clouds (written by `run --clouds`), split at the mid-plane, voxel
down-sampling, point-to-plane ICP of every view to the reference camera, normals oriented
towards each calibrated camera; then Poisson depth 8 on the same hole-filled foot cloud Pedis
meshes (Open3D has no top/sole filling; its Poisson on an open cloud balloons); its meshes are
measured by the same `pedis-cli measure`. Accuracy of both against the phantom's exact values and surfaces.

Usage: tests/bench/bench_foot_rgbd.py [--cli build/app/pedis-cli] [--seed 1] [--work DIR]
Needs /usr/bin/python3 with python3-open3d, python3-numpy, python3-scipy (Debian).
"""
import argparse, json, os, subprocess, sys, tempfile, time

import numpy as np
import open3d as o3d
from scipy.spatial import cKDTree

KEYS = ["foot_length", "foot_width", "ball_girth", "instep_girth", "short_heel_girth",
        "metatarsus_height", "tarsus_height", "talus_height"]


def cli(args, exe):
    r = subprocess.run([exe] + args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("pedis-cli %s failed: %s" % (" ".join(args), r.stderr.strip()[-400:]))
    return r.stdout


def p95_to_surface(mesh_path, exact_path):
    exact = o3d.io.read_triangle_mesh(exact_path)
    o3d.utility.random.seed(1)
    ref = np.asarray(exact.sample_points_uniformly(400000).points)
    v = np.asarray(o3d.io.read_triangle_mesh(mesh_path).vertices)
    d, _ = cKDTree(ref).query(v)
    return float(np.percentile(d, 95)), float(np.percentile(d[v[:, 1] > 12], 95))


def open3d_register(views, centres, sign):
    """One foot's registration through Open3D: views are the camera clouds (world mm), sign +1
    left, -1 right. Returns the merged cloud with normals oriented towards each camera."""
    feet = []
    for pts in views:
        p = pts[(sign * pts[:, 0] > 0) & (pts[:, 1] >= 1.5)]
        feet.append(o3d.geometry.PointCloud(o3d.utility.Vector3dVector(p)))
    ref = int(np.argmax([len(f.points) for f in feet]))
    model = feet[ref].voxel_down_sample(2.0)
    model.estimate_normals(o3d.geometry.KDTreeSearchParamRadius(6.0))
    merged = o3d.geometry.PointCloud()
    for i, f in enumerate(feet):
        if len(f.points) < 100:
            continue
        T = np.eye(4)
        if i != ref:
            src = f.voxel_down_sample(2.0)
            src.estimate_normals(o3d.geometry.KDTreeSearchParamRadius(6.0))
            est = o3d.pipelines.registration.TransformationEstimationPointToPlane()
            for dist, it in ((10.0, 10), (3.0, 50)):
                T = o3d.pipelines.registration.registration_icp(
                    src, model, dist, T, est,
                    o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=it)).transformation
        g = o3d.geometry.PointCloud(f).transform(T)
        g.estimate_normals(o3d.geometry.KDTreeSearchParamRadius(4.0))
        g.orient_normals_towards_camera_location((T @ np.append(centres[i], 1.0))[:3])
        merged += g
        if i != ref:
            model += g.voxel_down_sample(2.0)
    return merged.voxel_down_sample(1.0)


def open3d_mesh(filled_path):
    """Poisson depth 8 through Open3D on the same closed (hole-filled) cloud Pedis meshes."""
    cloud = o3d.io.read_point_cloud(filled_path).voxel_down_sample(1.5)
    mesh, _ = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(cloud, depth=8, n_threads=1)
    return mesh


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", default=os.path.join(os.path.dirname(__file__), "../../build/app/pedis-cli"))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work", default=None)
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="pedis-bench-")
    session, out, o3dout = (os.path.join(work, d) for d in ("session", "pedis", "open3d"))
    if not os.path.exists(os.path.join(session, "session.json")):
        cli(["simulate", "foot-rgbd", "--out", session, "--seed", str(a.seed)], a.cli)
    truth = json.load(open(os.path.join(session, "ground_truth.json")))

    cli(["run", "foot", "--session", session, "--out", out, "--clouds"], a.cli)
    m = json.load(open(os.path.join(out, "measurements.json")))
    tl = m["timeline_ms"]
    start = tl["capture"][1]
    pedis_ms = max(tl["left_measure"][1], tl["right_measure"][1]) - start
    print("Pedis %s, seed %d, %d cores" % (cli(["--version"], a.cli).strip(), a.seed, os.cpu_count()))
    print("\nPedis stages after the averaged frames (ms, start..end from the end of the averaging):")
    for st in sorted((s for s in tl if tl[s][0] >= start), key=lambda s: tl[s][0]):
        print("  %-16s %6d  (%d..%d)" % (st, tl[st][1] - tl[st][0], tl[st][0] - start, tl[st][1] - start))

    # Open3D on the same camera clouds (written by run --clouds) with the calibrated poses.
    cams = sorted(f for f in os.listdir(os.path.join(out, "clouds")) if f.startswith("clouds_camera_"))
    views = [np.asarray(o3d.io.read_point_cloud(os.path.join(out, "clouds", f)).points) for f in cams]
    poses = {c["camera"]: np.array(c["T_world_camera_mm"]) for c in m["calibration"]["cameras"]}
    centres = [poses[f[len("clouds_"):-len(".ply")]][:3, 3] for f in cams]
    os.makedirs(o3dout, exist_ok=True)
    o3d_ms = {}
    o3d_meas = {}
    for foot, sign in (("left", 1), ("right", -1)):
        t = time.perf_counter()
        open3d_register(views, centres, sign)
        o3d_ms[foot + "_register"] = 1000 * (time.perf_counter() - t)
        t = time.perf_counter()
        mesh = open3d_mesh(os.path.join(out, "clouds", foot + "_filled.ply"))
        o3d_ms[foot + "_mesh"] = 1000 * (time.perf_counter() - t)
        path = os.path.join(o3dout, foot + ".ply")
        o3d.io.write_triangle_mesh(path, mesh)
        o3d_meas[foot] = json.loads(cli(["measure", path, "--foot", foot, "--json"], a.cli))[foot]
        # Open3D has no foot measurement: count Pedis's measurement stage time for it.
        o3d_ms[foot + "_measure (Pedis)"] = tl[foot + "_measure"][1] - tl[foot + "_measure"][0]
    o3d_total = sum(o3d_ms.values())
    print("\nOpen3D %s, one foot after the other: ICP on the same camera clouds, Poisson on the same "
          "hole-filled cloud, measured by pedis-cli measure (ms):" % o3d.__version__)
    for k, v in o3d_ms.items():
        print("  %-16s %6d" % (k, v))

    print("\nAccuracy against the phantom (error in mm; p95 surface distance in mm):")
    print("  %-20s %9s %9s %9s %9s" % ("", "Pedis L", "Pedis R", "Open3D L", "Open3D R"))
    worst = {"pedis": 0.0, "open3d": 0.0}
    for k in KEYS:
        row = []
        for who, res in (("pedis", m), ("open3d", o3d_meas)):
            for foot in ("left", "right"):
                err = res[foot][k] - truth[foot][k]
                worst[who] = max(worst[who], abs(err))
                row.append(err)
        print("  %-20s %+9.2f %+9.2f %+9.2f %+9.2f" % (k, *row))
    for label, idx in (("p95 whole mesh", 0), ("p95 above 12 mm", 1)):
        vals = [p95_to_surface(os.path.join(d, f + ".ply"), os.path.join(session, "ground_truth", f + ".ply"))[idx]
                for d in (out, o3dout) for f in ("left", "right")]
        print("  %-20s %9.2f %9.2f %9.2f %9.2f" % (label, *vals))
    print("\nFrom averaged frames to both feet measured: Pedis %.2f s, Open3D %.2f s, ratio %.1fx "
          "(target: Pedis under 2 s); worst measurement error Pedis %.2f mm, Open3D %.2f mm"
          % (pedis_ms / 1000, o3d_total / 1000, o3d_total / pedis_ms, worst["pedis"], worst["open3d"]))


if __name__ == "__main__":
    main()
