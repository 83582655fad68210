#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets (tests/fuzz/corpus/<target>/) from the real sample
files: samples/memorial-615b, tests/data/import/fds-model-tunnel and tests/data/import/routes.
Envelopes are written in protobuf text format below and encoded with protoc. Rerun it after a
change to the samples or the protocol; the output is deterministic.

Usage: tests/fuzz/make_corpus.py   (from anywhere; needs protoc on PATH)
"""
import pathlib
import shutil
import struct
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "tests" / "fuzz" / "corpus"
SAMPLE = ROOT / "samples" / "memorial-615b"
FDS = ROOT / "tests" / "data" / "import" / "fds-model-tunnel"
ROUTES = ROOT / "tests" / "data" / "import" / "routes"
EXP = 'experiment: "memorial-615b"'

# One request of every kind the service answers, valid for the sample, plus a few it refuses.
REQUESTS = {
    "list": "request_id: 1 list_experiments_request {}",
    "metadata": f"request_id: 2 get_metadata_request {{ {EXP} }}",
    "frame": f'request_id: 3 get_frame_request {{ {EXP} time_s: 300 fields: "temperature" nx: 6 ny: 3 nz: 4 }}',
    "frame-region": f'request_id: 4 get_frame_request {{ {EXP} time_s: 900 fields: "temperature" '
                    'region { lo_m { x: 500 y: -4 z: 0 } hi_m { x: 700 y: 4 z: 7 } } nx: 5 ny: 2 nz: 3 }',
    "probe": f'request_id: 5 probe_request {{ {EXP} time_s: 600 fields: "temperature" fields: "co" '
             'fields: "visibility" points { x: 600 y: 0 z: 2 } points { x: 320.4 y: 1 z: 5 } method: "idw" }',
    "visibility": f"request_id: 6 visibility_request {{ {EXP} time_s: 700 from_m {{ x: 400 y: 0 z: 1.8 }} "
                  'direction { x: 1 y: 0 z: 0 } fixed_step_m: 0.5 }',
    "dose": f"request_id: 7 dose_request {{ {EXP} waypoints {{ position_m {{ x: 650 y: 0 z: 1.6 }} }} "
            "waypoints { position_m { x: 800 y: 1 z: 1.6 } } speed_m_s: 1.2 start_time_s: 600 "
            'mode: "fds" activity: "heavy" rule: "seed-samples" }',
    "dose-timed": f"request_id: 8 dose_request {{ {EXP} waypoints {{ position_m {{ x: 650 y: 0 z: 1.6 }} time_s: 600 }} "
                  "waypoints { position_m { x: 700 y: 0 z: 1.6 } time_s: 660 } }",
    "sweep": f"request_id: 9 sweep_request {{ {EXP} waypoints {{ position_m {{ x: 650 y: 0 z: 1.6 }} }} "
             "waypoints { position_m { x: 850 y: 0 z: 1.6 } } speed_m_s: 1.5 from_s: 0 to_s: 900 every_s: 300 }",
    # Regression (found by fuzzing): a step too short ever to advance the ray hung the worker.
    "visibility-tiny-step": f"request_id: 19 visibility_request {{ {EXP} time_s: 700 from_m {{ x: 400 y: 0 z: 1.8 }} "
                            "direction { x: 1 } fixed_step_m: 5.450188595210433e-107 }",
    "sensor-series": f'request_id: 10 sensor_series_request {{ {EXP} sensor_id: "TC_214_A" }}',
    "status": "request_id: 11 server_status_request {}",
    "begin-upload": "request_id: 12 begin_upload_request { total_bytes: 4096 }",
    "upload-chunk": 'request_id: 13 upload_chunk_request { upload_id: "0123456789abcdef0123456789abcdef" '
                    'path: "sensors.csv" offset: 0 data: "id,kind,quantity,unit,x_m,y_m,z_m\\n" }',
    "import": 'request_id: 14 import_request { upload_id: "0123456789abcdef0123456789abcdef" replace: true }',
    "delete": 'request_id: 15 delete_request { experiment: "not-there" }',
    "hello": 'request_id: 16 hello { protocol_version: 1 client_name: "fuzz" }',
    "reply-kind": "request_id: 17 list_experiments_reply {}",
    # The analysis requests (issue 18).
    "history": f'request_id: 20 history_request {{ {EXP} fields: "temperature" fields: "fed" '
               'points { x: 616 y: 0 z: 7 } times { from_s: 0 to_s: 600 every_s: 60 } }',
    "front": f'request_id: 21 front_request {{ {EXP} field: "visibility" level: 10 nx: 50 '
             'times { every_s: 120 } }',
    "compare": 'request_id: 22 compare_request { experiment_a: "memorial-615b" experiment_b: "memorial-615b" '
               'sensor_ids: "TC_214_A" time_shift_s: 30 include_series: true }',
    "difference": 'request_id: 23 difference_request { experiment_a: "memorial-615b" experiment_b: "memorial-615b" '
                  'field: "temperature" plane { axis: AXIS_X position_m: 620 } nu: 8 nv: 6 since_ignition_s: 300 }',
}


def text_literal(text):
    """`text` as a protobuf text-format string literal."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


# The live requests (issue 19): a live experiment made from the linear test bundle's files, rows for
# it (the fuzz world keeps only the sample, so they meet no live experiment unless mutated into one).
LINEAR = ROOT / "tests" / "data" / "linear-tunnel"
LIVE_TOML = (LINEAR / "experiment.toml").read_text().replace('name = "linear-tunnel"', 'name = "live-fuzz"')
LIVE_COLUMNS = " ".join(f'columns: "{c}"' for c in (LINEAR / "readings.csv").read_text().splitlines()[0].split(",")[1:])
LIVE_VALUES = " ".join(f"values: {20 + v}" for v in range(9))
REQUESTS.update({
    "create-live": f"request_id: 24 create_live_request {{ experiment_toml: {text_literal(LIVE_TOML)} "
                   f"sensors_csv: {text_literal((LINEAR / 'sensors.csv').read_text())} signals: \"hrr_kw\" late_window_s: 30 }}",
    "append-rows": f'request_id: 25 append_rows_request {{ experiment: "live-fuzz" {LIVE_COLUMNS} times_s: 0 '
                   f'{LIVE_VALUES} source: "readings.csv" first_line: 2 }}',
    "append-rows-sample": f'request_id: 26 append_rows_request {{ {EXP} table: LIVE_TABLE_SIGNALS columns: "hrr_kw" '
                          'times_s: 1 values: 5 }',
    "close-live": f"request_id: 27 close_live_request {{ {EXP} }}",
})


def encode(text, message="Envelope"):
    return subprocess.run(
        ["protoc", f"--encode=tunnelsight.v1.{message}", f"-I{ROOT / 'proto'}", "tunnelsight.proto"],
        input=text.encode(), capture_output=True, check=True).stdout


def frame(payload):
    return struct.pack(">I", len(payload)) + payload


# scene: the request kinds in the order of tests/fuzz/scene_fuzz.cpp, then "wait".
SCENE_KINDS = ["OpenSceneRequest", "UpdateSceneRequest", "CloseSceneRequest", "PlaybackRequest",
               "JoinSessionRequest", "LeaveSessionRequest", "SetCameraRequest", "HandOverRequest",
               "SetFollowRequest", "ClockSyncRequest", "wait"]
SPEC = f'spec {{ {EXP} fields: "temperature" nx: 8 ny: 2 nz: 3 }}'
CAMERA = "camera { eye_m { x: 300 y: 0 z: 2 } look_at_m { x: 400 y: 0 z: 2 } up { z: 1 } fov_y_deg: 60 }"


def scene_input(tokens, records):
    """Byte 0: the tokens of connections A and B (0 none, 1 read, 2 write, 3 admin); then per record
    the selector (kind << 1 | connection), the payload's length (2 bytes, little-endian), the
    payload: the request message, or for "wait" one byte of milliseconds."""
    out = bytes([tokens[0] | tokens[1] << 2])
    for conn, kind, text in records:
        payload = bytes([int(text)]) if kind == "wait" else encode(text, kind)
        out += bytes([SCENE_KINDS.index(kind) << 1 | conn]) + struct.pack("<H", len(payload)) + payload
    return out


def scene_corpus():
    A, B = 0, 1
    return {
        "open-play-update-close": scene_input((1, 1), [
            (A, "OpenSceneRequest", f"{SPEC} time_s: 300"),
            (A, "PlaybackRequest", "scene_id: 1 speed: 16"),
            (A, "PlaybackRequest", "scene_id: 1 play: true"),
            (A, "wait", "15"),
            (A, "UpdateSceneRequest", f'scene_id: 1 spec {{ {EXP} fields: "co" fields: "visibility" nx: 4 ny: 2 nz: 2 '
                                      "encoding: ENCODING_QUANT8 }"),
            (A, "wait", "10"),
            (A, "PlaybackRequest", "scene_id: 1 seek_s: 900"),
            (A, "CloseSceneRequest", "scene_id: 1")]),
        "shared-session": scene_input((2, 1), [
            (A, "JoinSessionRequest", f'session: "wall" {EXP} lead: true'),
            (A, "OpenSceneRequest", f'{SPEC} session: "wall" lookahead_s: 1'),
            (B, "JoinSessionRequest", 'session: "wall" follow: FOLLOW_CLOCK'),
            (B, "OpenSceneRequest", f'{SPEC} session: "wall"'),
            (A, "PlaybackRequest", 'session: "wall" real_time: true'),
            (A, "SetCameraRequest", f'session: "wall" {CAMERA}'),
            (A, "wait", "8"),
            (A, "HandOverRequest", 'session: "wall" to_member_id: 2'),
            (B, "PlaybackRequest", 'session: "wall" step: -3'),
            (B, "SetFollowRequest", 'session: "wall" follow: DETACHED'),
            (B, "PlaybackRequest", "scene_id: 1 play: true"),
            (A, "LeaveSessionRequest", 'session: "wall"'),
            (B, "SetFollowRequest", 'session: "wall" follow: FOLLOW_CLOCK_AND_CAMERA'),
            (B, "wait", "5")]),
        "plane-backwards-loop": scene_input((1, 3), [
            (B, "OpenSceneRequest", f'spec {{ {EXP} fields: "temperature" fields: "co" plane {{ axis: AXIS_X '
                                    'position_m: 610 } ny: 6 nz: 5 encoding: ENCODING_QUANT16 nearest_sensor: true '
                                    'method: "idw" } time_s: 1200'),
            (B, "PlaybackRequest", "scene_id: 1 loop: true"),
            (B, "PlaybackRequest", "scene_id: 1 speed: -8"),
            (B, "PlaybackRequest", "scene_id: 1 play: true"),
            (B, "wait", "12"),
            (B, "PlaybackRequest", "scene_id: 1 step: 2"),
            (B, "ClockSyncRequest", "client_send_s: 12.5")]),
        "refused": scene_input((0, 1), [
            (A, "OpenSceneRequest", f"{SPEC} time_s: 300"),
            (B, "CloseSceneRequest", "scene_id: 5"),
            (B, "OpenSceneRequest", 'spec { fields: "temperature" nx: 2 ny: 2 nz: 2 }'),
            (B, "OpenSceneRequest", f'spec {{ {EXP} fields: "temperature" nx: 2000 ny: 2000 nz: 2000 }}'),
            (B, "HandOverRequest", 'session: "none" to_member_id: 9'),
            (B, "JoinSessionRequest", 'session: "bad name!"'),
            (A, "ClockSyncRequest", "client_send_s: 1")]),
    }


def write(target, name, data):
    d = OUT / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data)


def small_bundle():
    """The sample cut down to three thermocouple piles, one CO and one velocity sensor, every 6th
    row: small enough for the fuzzer to mutate quickly, still a bundle the importer accepts."""
    keep = lambda sid: sid.split("_")[1] in ("214", "209", "207") and sid.startswith("TC_") \
        or sid in ("CO_209_C", "VEL_209_A")
    sensors = (SAMPLE / "sensors.csv").read_text().splitlines()
    sensors = [sensors[0]] + [l for l in sensors[1:] if keep(l.split(",")[0])]
    ids = {l.split(",")[0] for l in sensors[1:]}

    def table(lines, columns):
        header = lines[0].split(",")
        cols = [i for i, h in enumerate(header) if i == 0 or h in columns]
        rows = [lines[0]] + lines[1::6]
        return "\n".join(",".join(r.split(",")[i] for i in cols) for r in rows) + "\n"

    readings = table((SAMPLE / "readings.csv").read_text().splitlines(), ids)
    signals = table((SAMPLE / "signals.csv").read_text().splitlines(), {"hrr_kw", "airflow_loop209_m3_s"})
    toml = (SAMPLE / "experiment.toml").read_text()
    return [toml, "\n".join(sensors) + "\n", readings, signals]


def main():
    if OUT.exists():
        shutil.rmtree(OUT)
    env = {name: encode(text) for name, text in REQUESTS.items()}

    # service: a role byte (0 none, 1 read, 2 write, 3 admin; +4: a token id), then the Envelope.
    for name, payload in env.items():
        role = 3 if name in ("begin-upload", "upload-chunk", "import", "delete", "create-live", "append-rows",
                             "append-rows-sample", "close-live") else 1
        write("service", name, bytes([role | 4]) + payload)
    write("service", "delete-sample", bytes([2 | 4]) + encode(f"request_id: 18 delete_request {{ {EXP} }}"))

    # session: what a client writes, Hello first.
    hello = frame(encode('request_id: 1 hello { protocol_version: 1 client_name: "fuzz" }'))
    hello_write = frame(encode('request_id: 1 hello { protocol_version: 1 token: "fuzz-write-token-000001" }'))
    write("session", "hello", hello)
    write("session", "hello-requests", hello + b"".join(frame(env[n]) for n in ("list", "frame", "probe", "status")))
    write("session", "hello-token-requests", hello_write + frame(env["begin-upload"]) + frame(env["delete"]))
    write("session", "hello-bad-token", frame(encode('request_id: 1 hello { protocol_version: 1 token: "nope" }')))
    write("session", "hello-wrong-version", frame(encode("request_id: 1 hello { protocol_version: 7 }")))
    write("session", "request-before-hello", frame(env["list"]) + hello)
    write("session", "hello-twice", hello + hello)
    write("session", "hello-then-truncated", hello + frame(env["metadata"])[:-3])
    write("session", "hello-then-zero-length", hello + b"\0\0\0\0")

    for name, data in scene_corpus().items():
        write("scene", name, data)

    # framing: byte 0 the chunk size (0: all at once), byte 1 the limit (< 128: the default), then
    # the stream.
    stream = b"".join(frame(env[n]) for n in ("hello", "list", "frame", "probe", "dose"))
    write("framing", "requests-whole", b"\x00\x00" + stream)
    write("framing", "requests-by-3", b"\x03\x00" + stream)
    write("framing", "requests-by-1-small-limit", b"\x01\xd0" + stream)
    write("framing", "zero-length", b"\x05\x00" + frame(env["status"]) + b"\0\0\0\0")
    write("framing", "over-limit", b"\x02\x90" + frame(env["sweep"]))
    write("framing", "not-an-envelope", b"\x00\x00" + frame(b"\xff\xff\xff"))

    # bundle: the files separated by NUL bytes.
    files = [f.encode() for f in small_bundle()]
    write("bundle", "memorial-615b-small", b"\0".join(files))
    write("bundle", "memorial-615b-small-no-signals", b"\0".join(files[:3]))

    # fds: CASE.fds, NUL, the first rows of CASE_devc.csv (two header rows, then data).
    devc = (FDS / "model_tunnel_devc.csv").read_text().splitlines()
    fds = (FDS / "model_tunnel.fds").read_bytes()
    write("fds", "model-tunnel", fds + b"\0" + "\n".join(devc[:10]).encode() + b"\n")
    # Regression (found by fuzzing): a value beyond float32 was stored as infinity.
    cells = devc[2].split(",")
    cells[1] = " 2.0000000E+081"
    # Regression (found by fuzzing): a CHID that is not UTF-8 became the title.
    write("fds", "chid-not-utf8", fds.replace(b"CHID='model_tunnel'", b"CHID='model_t\xc1nnel'") + b"\0" +
          "\n".join(devc[:10]).encode() + b"\n")
    write("fds", "beyond-float32", fds + b"\0" + "\n".join(devc[:2] + [",".join(cells)] + devc[3:10]).encode() + b"\n")

    # route: the sample routes, and the other spellings ts/import/route.h allows.
    for f in sorted(ROUTES.iterdir()):
        write("route", f.name, f.read_bytes())
    write("route", "untimed.csv", b"x_m , y_m , z_m\r\n-300,0,1.6\r\n\r\n0,0,1.6\r\n")
    write("route", "arrays.json", b"[[-300, 0, 1.6, 600], [0, 0, 1.6, 830]]")
    write("route", "objects.json", b'\xef\xbb\xbf[{"x_m": 1e2, "y_m": -0.5, "z_m": 1.6}]')


if __name__ == "__main__":
    main()
