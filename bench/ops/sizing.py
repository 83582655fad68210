#!/usr/bin/python3
"""Sizing: the server's resident memory per experiment held, per streaming viewer and per scene.

Starts the built tunnelsight-server on a fresh database of the given bundles and reads its resident
set (/proc/PID/status VmRSS, the same figure as ServerStatusReply.resident_bytes) at each step:
started; after each experiment is first used (metadata, a frame, a dose, which load it and its
field model); then with N viewers (one connection each, one whole-tunnel scene of temperature and
CO playing at 16x, looping, every keyframe read) for N = 1, 8, 32, after a settling time. Prints a
Markdown table (docs/bench/sizing.md is its output). Uses the Python client (docs/examples).

  bench/ops/sizing.py --build build/ci --bundle samples/memorial-615b --fds tests/data/import/fds-model-tunnel/model_tunnel.fds \\
      tests/data/import/fds-model-tunnel/model_tunnel_devc.csv
"""
import argparse
import os
import subprocess
import sys
import tempfile
import threading
import time

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.dirname(os.path.dirname(here))


def rss_mib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(repo, "build/ci"))
    ap.add_argument("--bundle", action="append", default=[], help="a bundle folder (repeatable)")
    ap.add_argument("--fds", action="append", default=[], nargs=2, metavar=("CASE.fds", "CASE_devc.csv"),
                    help="an FDS case, imported with --fds (repeatable)")
    ap.add_argument("--viewers", default="1,8,32")
    ap.add_argument("--settle-s", type=float, default=8.0)
    ap.add_argument("--grid", default="100,16,16", help="a scene's nx,ny,nz")
    ap.add_argument("--distinct", action="store_true", help="every viewer a scene of its own grid (no shared frames)")
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(args.build, "python"))
    sys.path.insert(0, os.path.join(repo, "docs/examples"))
    import tunnelsight_pb2 as pb
    import tunnelsight_client as tc
    tc.pb = pb

    work = tempfile.mkdtemp(prefix="ts-sizing-")
    db = os.path.join(work, "sizing.db")
    cli = os.path.join(args.build, "server/cli/tunnelsight")
    for bundle in args.bundle:
        subprocess.run([cli, "--db", db, "import", bundle], check=True, stdout=subprocess.DEVNULL)
    for case in args.fds:
        subprocess.run([cli, "--db", db, "import", "--fds", *case], check=True, stdout=subprocess.DEVNULL)
    server = subprocess.Popen([os.path.join(args.build, "server/tunnelsight-server"), "--db", db,
                               "--listen", "127.0.0.1:0"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        port = int(server.stdout.readline().strip().rsplit(":", 1)[1])
        rows = []
        time.sleep(0.5)
        rows.append(("server started, nothing asked", rss_mib(server.pid), ""))
        client = tc.Connection("127.0.0.1", port)
        names = [e.name for e in client.call("list_experiments_request", pb.ListExperimentsRequest())
                 .list_experiments_reply.experiments]
        metas = {}
        for name in names:
            before = rss_mib(server.pid)
            meta = client.call("get_metadata_request", pb.GetMetadataRequest(experiment=name)).get_metadata_reply
            metas[name] = meta
            t = meta.keyframe_times_s[len(meta.keyframe_times_s) // 2]
            client.call("get_frame_request", pb.GetFrameRequest(experiment=name, time_s=t, fields=["temperature"], nx=100, ny=16, nz=16))
            samples = sum(1 for _ in meta.sensors)
            after = rss_mib(server.pid)
            rows.append((f"experiment {name} first used ({samples} sensors, {len(meta.keyframe_times_s)} keyframe times)",
                         after, f"+{after - before:.1f}"))
        name = max(names, key=lambda n: len(metas[n].keyframe_times_s))  # the longest record
        nx, ny, nz = (int(v) for v in args.grid.split(","))
        viewers, stop = [], threading.Event()

        def view(c):
            try:
                while not stop.is_set():
                    c.next_push("keyframe", 5.0)
            except Exception:
                pass

        for target in (int(v) for v in args.viewers.split(",")):
            before = rss_mib(server.pid)
            added = 0
            while len(viewers) < target:
                c = tc.Connection("127.0.0.1", port)
                # --distinct: each viewer its own grid, so no two scenes share a frame.
                own_nx = nx + len(viewers) if args.distinct else nx
                spec = pb.SceneSpec(experiment=name, fields=["temperature", "co"], nx=own_nx, ny=ny, nz=nz,
                                    encoding=pb.ENCODING_QUANT16)
                reply = c.call("open_scene_request", pb.OpenSceneRequest(spec=spec, time_s=metas[name].keyframe_times_s[0]))
                sid = reply.open_scene_reply.scene_id
                c.call("playback_request", pb.PlaybackRequest(scene_id=sid, loop=True))
                c.call("playback_request", pb.PlaybackRequest(scene_id=sid, speed=16))
                c.call("playback_request", pb.PlaybackRequest(scene_id=sid, play=True))
                th = threading.Thread(target=view, args=(c,), daemon=True)
                th.start()
                viewers.append((c, th))
                added += 1
            time.sleep(args.settle_s)
            after = rss_mib(server.pid)
            kind = "each its own grid" if args.distinct else "the same scene"
            rows.append((f"{target} viewers streaming {name} ({nx}x{ny}x{nz}, 2 fields, 16x, {kind})", after,
                         f"+{after - before:.1f} for {added} ({(after - before) / added:.2f} each)"))
        stop.set()
        status = client.call("server_status_request", pb.ServerStatusRequest()).server_status_reply
        print("| step | server resident (MiB) | change (MiB) |")
        print("|---|---:|---|")
        for what, mib, change in rows:
            print(f"| {what} | {mib:.1f} | {change} |")
        print()
        print(f"Frame cache at the end: {status.frame_cache_bytes / 2**20:.1f} MiB, "
              f"{status.frames_computed} frames computed of {status.frame_cache_lookups} lookups; "
              f"ServerStatusReply.resident_bytes {status.resident_bytes / 2**20:.1f} MiB.")
    finally:
        server.terminate()
        server.wait(10)


if __name__ == "__main__":
    main()
