#!/usr/bin/env python3
"""A tunnelsight client in Python, written only from proto/README.md and proto/tunnelsight.proto.

It needs Debian's python3-protobuf and the module protoc generates from proto/tunnelsight.proto
(the build writes it to <build>/python/tunnelsight_pb2.py; or run
`protoc --proto_path=proto --python_out=OUT proto/tunnelsight.proto`). Pass that folder with
--pb-dir or put it on PYTHONPATH.

    tunnelsight_client.py --server 127.0.0.1:7420 list
    tunnelsight_client.py --server 127.0.0.1:7420 dose EXPERIMENT --route route.csv --speed 1.2
    tunnelsight_client.py --server 127.0.0.1:7420 keyframes EXPERIMENT --count 3 --encoding quant8

Live experiments (a token of role write: --token or TUNNELSIGHT_TOKEN), so that any acquisition
system can feed one; append_rows() is the call to copy:

    tunnelsight_client.py --server 127.0.0.1:7420 create-live BUNDLE_DIR [--name NAME]
    tunnelsight_client.py --server 127.0.0.1:7420 append-rows EXPERIMENT --csv readings.csv
    tunnelsight_client.py --server 127.0.0.1:7420 close-live EXPERIMENT

Every command prints one JSON document on stdout; a server error is printed on stderr
("error: NOT_FOUND (experiment): no experiment named 'x'") with exit status 1.
"""

import argparse
import array
import csv
import json
import os
import socket
import struct
import sys
import time

PROTOCOL_VERSION = 1
MAX_MESSAGE_BYTES = 64 * 1024 * 1024  # proto/README.md, "Framing"

pb = None  # the generated module, imported in main() once --pb-dir is known


class ServerError(Exception):
    """An ErrorReply: code name, offending field and message."""

    def __init__(self, error):
        self.code = pb.ErrorCode.Name(error.code).replace("ERROR_CODE_", "")
        self.field = error.field
        super().__init__(f"{self.code} ({error.field or '-'}): {error.message}")


class Connection:
    """One framed connection: 4-byte big-endian length, then one Envelope (proto/README.md)."""

    def __init__(self, host, port, token="", timeout_s=10.0):
        self.sock = socket.create_connection((host, port), timeout=timeout_s)
        self.next_id = 1
        self.pushes = []  # Keyframe / SessionState envelopes that arrived while waiting for a reply
        reply = self.call("hello", pb.Hello(protocol_version=PROTOCOL_VERSION,
                                            client_name="tunnelsight_client.py", token=token))
        self.server_version = reply.hello_reply.server_version
        self.role = reply.hello_reply.role

    def close(self):
        self.sock.close()

    def _send(self, envelope):
        payload = envelope.SerializeToString()
        self.sock.sendall(struct.pack(">I", len(payload)) + payload)

    def _read_exact(self, n):
        chunks = []
        while n > 0:
            chunk = self.sock.recv(min(n, 1 << 20))
            if not chunk:
                raise ConnectionError("the server closed the connection")
            chunks.append(chunk)
            n -= len(chunk)
        return b"".join(chunks)

    def receive(self):
        (length,) = struct.unpack(">I", self._read_exact(4))
        if length == 0 or length > MAX_MESSAGE_BYTES:
            raise ConnectionError(f"bad frame length {length}")
        envelope = pb.Envelope()
        envelope.ParseFromString(self._read_exact(length))
        return envelope

    def call(self, body_name, message):
        """Sends one request and returns the reply with its id; pushes meanwhile are kept."""
        request_id = self.next_id
        self.next_id += 1
        envelope = pb.Envelope(request_id=request_id)
        getattr(envelope, body_name).CopyFrom(message)
        self._send(envelope)
        while True:
            reply = self.receive()
            if reply.request_id == request_id:
                if reply.WhichOneof("body") == "error":
                    raise ServerError(reply.error)
                return reply
            if reply.WhichOneof("body") == "error":  # id 0: about the stream itself
                raise ServerError(reply.error)
            self.pushes.append(reply)

    def next_push(self, kind, timeout_s):
        """The next pushed envelope whose body is `kind` ("keyframe", "session_state")."""
        deadline = time.monotonic() + timeout_s
        while True:
            for i, envelope in enumerate(self.pushes):
                if envelope.WhichOneof("body") == kind:
                    return self.pushes.pop(i)
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError(f"no {kind} within {timeout_s} s")
            self.sock.settimeout(left)
            envelope = self.receive()
            if envelope.WhichOneof("body") == "error":
                raise ServerError(envelope.error)
            self.pushes.append(envelope)


def decode_field(field):
    """An EncodedField's values as a list of floats (NaN where unknown), proto/README.md "Scenes"."""
    if field.encoding == pb.ENCODING_FLOAT32:
        values = array.array("f")
        values.frombytes(field.values)
        if sys.byteorder != "little":
            values.byteswap()
        return list(values)
    if field.encoding == pb.ENCODING_QUANT16:
        codes = array.array("H")
        codes.frombytes(field.values)
        if sys.byteorder != "little":
            codes.byteswap()
        nan_code = 0xFFFF
    else:
        codes = array.array("B", field.values)
        nan_code = 0xFF
    return [float("nan") if c == nan_code else field.offset + c * field.scale for c in codes]


def read_route(path):
    """x_m,y_m,z_m[,t_s] rows, a header line allowed (docs/cli.md)."""
    waypoints = []
    with open(path, newline="") as f:
        for line_no, row in enumerate(csv.reader(f), start=1):
            if not row or row[0].strip().startswith("#"):
                continue
            try:
                values = [float(v) for v in row]
            except ValueError:
                if line_no == 1:
                    continue  # the header
                raise SystemExit(f"{path}:{line_no}: not a number in {row}")
            if len(values) not in (3, 4):
                raise SystemExit(f"{path}:{line_no}: expected x_m,y_m,z_m[,t_s], got {len(values)} columns")
            waypoint = pb.RouteWaypoint(position_m=pb.Vec3(x=values[0], y=values[1], z=values[2]))
            if len(values) == 4:
                waypoint.time_s = values[3]
            waypoints.append(waypoint)
    return waypoints


def vec(v):
    return [v.x, v.y, v.z]


def command_list(conn, _args):
    reply = conn.call("list_experiments_request", pb.ListExperimentsRequest())
    return {"experiments": [
        {"name": e.name, "title": e.title, "scale": e.scale, "sensor_count": e.sensor_count,
         "start_time_s": e.start_time_s, "end_time_s": e.end_time_s, "live": e.live}
        for e in reply.list_experiments_reply.experiments]}


def command_dose(conn, args):
    request = pb.DoseRequest(experiment=args.experiment, waypoints=read_route(args.route),
                             mode=args.mode, activity=args.activity)
    if args.speed is not None:
        request.speed_m_s = args.speed
    if args.start is not None:
        request.start_time_s = args.start
    dose = conn.call("dose_request", request).dose_reply
    out = {"fed": dose.totals.fed, "gas": dose.totals.gas, "co2": dose.totals.co2,
           "heat": dose.totals.heat, "governing": dose.totals.governing, "steps": len(dose.steps)}
    for name, crossing in (("fed_0_3", "fed_0_3"), ("fed_1", "fed_1")):
        if dose.HasField(crossing):
            c = getattr(dose, crossing)
            out[name] = {"time_s": c.time_s, "position_m": vec(c.position_m)}
        else:
            out[name] = None
    return out


def command_front(conn, args):
    request = pb.FrontRequest(experiment=args.experiment, field=args.field, level=args.level,
                              times=pb.TimeSpan(every_s=args.every))
    front = conn.call("front_request", request).front_reply
    out = {"field": front.field, "unit": front.unit, "level": front.level, "z_m": front.z_m,
           "points": len(front.x_m), "times": len(front.times_s)}
    for side in ("upstream", "downstream"):
        name = side + "_speed_m_s"
        out[name] = getattr(front, name) if front.HasField(name) else None
        reached = [getattr(f, side + "_x_m") for f in front.fronts if f.HasField(side + "_x_m")]
        out[side + "_farthest_x_m"] = (max(reached, key=lambda x: abs(x - front.fire_x_m))
                                       if reached else None)
    return out


def command_history(conn, args):
    x, y, z = (float(c) for c in args.at.split(","))
    request = pb.HistoryRequest(experiment=args.experiment, fields=args.fields.split(","),
                                points=[pb.Vec3(x=x, y=y, z=z)], times=pb.TimeSpan(every_s=args.every))
    history = conn.call("history_request", request).history_reply
    return {"times_s": list(history.times_s),
            "fields": {f.name: {"unit": f.unit, "values": list(f.values)} for f in history.fields}}


def command_keyframes(conn, args):
    encoding = {"float32": pb.ENCODING_FLOAT32, "quant16": pb.ENCODING_QUANT16,
                "quant8": pb.ENCODING_QUANT8}[args.encoding]
    spec = pb.SceneSpec(experiment=args.experiment, fields=args.fields.split(","),
                        nx=args.nx, ny=args.ny, nz=args.nz, encoding=encoding)
    if args.section_x is not None:
        spec.plane.CopyFrom(pb.Plane(axis=pb.AXIS_X, position_m=args.section_x))
    opened = conn.call("open_scene_request",
                       pb.OpenSceneRequest(spec=spec, time_s=args.time)).open_scene_reply
    if args.play:
        conn.call("playback_request", pb.PlaybackRequest(scene_id=opened.scene_id, speed=args.play))
        conn.call("playback_request", pb.PlaybackRequest(scene_id=opened.scene_id, play=True))
    frames = []
    while len(frames) < args.count:
        keyframe = conn.next_push("keyframe", args.timeout).keyframe
        if keyframe.scene_id != opened.scene_id:
            continue
        fields = {}
        for field in keyframe.fields:
            values = decode_field(field)
            finite = [v for v in values if v == v]
            fields[field.name] = {"unit": field.unit, "count": len(values),
                                  "min": min(finite) if finite else None,
                                  "max": max(finite) if finite else None,
                                  "max_abs_error": field.max_abs_error,
                                  "bytes": len(field.values), "first": values[:4]}
        frames.append({"index": keyframe.index, "time_s": keyframe.time_s,
                       "grid": [keyframe.grid.nx, keyframe.grid.ny, keyframe.grid.nz],
                       "fields": fields})
    conn.call("close_scene_request", pb.CloseSceneRequest(scene_id=opened.scene_id))
    return {"scene_id": opened.scene_id, "keyframe_times": len(opened.keyframe_times_s),
            "keyframes": frames}


def create_live(conn, experiment_toml, sensors_csv, signals=(), late_window_s=0.0):
    """A new live experiment from a bundle's experiment.toml and sensors.csv texts; the reply.

    Both go as the files' bytes (str is sent as UTF-8).
    """
    def as_bytes(text):
        return text.encode("utf-8") if isinstance(text, str) else bytes(text)
    request = pb.CreateLiveRequest(experiment_toml=as_bytes(experiment_toml), sensors_csv=as_bytes(sensors_csv),
                                   signals=list(signals), late_window_s=late_window_s)
    return conn.call("create_live_request", request).create_live_reply


def append_rows(conn, experiment, columns, times_s, rows, table="readings", source="batch", first_line=1):
    """Appends rows to a live experiment, all or nothing; the reply (appended, duplicates, until_s, rows).

    `rows` holds one list of values per time, in the order of `columns` (sensor ids, or signal names
    with table="signals"); float("nan") is a missing sample. The server acknowledges only once the
    rows are durable; a row it has already with the same values comes back as a duplicate, so a
    batch whose reply was lost can simply be sent again. A refused batch (a value that is not finite,
    a row further behind the newest than the late window) is a ServerError naming source:line and
    the column, row r being line first_line + r, and none of its rows is stored.
    """
    values = []
    for r, row in enumerate(rows):
        if len(row) != len(columns):
            raise ValueError(f"row {r} has {len(row)} values for {len(columns)} columns")
        values.extend(row)
    request = pb.AppendRowsRequest(
        experiment=experiment,
        table=pb.LIVE_TABLE_SIGNALS if table == "signals" else pb.LIVE_TABLE_READINGS,
        columns=list(columns), times_s=list(times_s), values=values, source=source, first_line=first_line)
    return conn.call("append_rows_request", request).append_rows_reply


def close_live(conn, experiment):
    """Ends recording: the experiment becomes an ordinary one; the reply."""
    return conn.call("close_live_request", pb.CloseLiveRequest(experiment=experiment)).close_live_reply


def read_table(path):
    """A bundle-format table (time_s first, then one column per sensor or signal): columns, times and
    rows of floats (an empty cell or NaN: missing). Python's float() is laxer than the importer
    ("inf" passes): the server refuses what is not finite."""
    with open(path, newline="") as f:
        records = list(csv.reader(f))
    header = [c.strip() for c in records[0]]
    if header[0] != "time_s":
        raise SystemExit(f"{path}:1: the first column must be time_s")
    times, rows = [], []
    for line_no, record in enumerate(records[1:], start=2):
        if len(record) != len(header):
            raise SystemExit(f"{path}:{line_no}: {len(record)} cells, header has {len(header)}")
        try:
            times.append(float(record[0]))
            rows.append([float("nan") if c.strip() in ("", "NaN") else float(c) for c in record[1:]])
        except ValueError as e:
            raise SystemExit(f"{path}:{line_no}: {e}")
    return header[1:], times, rows


def command_create_live(conn, args):
    with open(os.path.join(args.bundle, "experiment.toml")) as f:
        toml = f.read()
    if args.name:
        toml = "\n".join(f'name = "{args.name}"' if line.startswith("name") and "=" in line else line
                         for line in toml.split("\n"))
    with open(os.path.join(args.bundle, "sensors.csv")) as f:
        sensors = f.read()
    signals = []
    signals_path = os.path.join(args.bundle, "signals.csv")
    if os.path.exists(signals_path):
        with open(signals_path, newline="") as f:
            signals = [c.strip() for c in next(csv.reader(f))[1:]]
    reply = create_live(conn, toml, sensors, signals, args.late_window)
    return {"experiment": reply.experiment, "sensor_count": reply.sensor_count,
            "late_window_s": reply.late_window_s}


def command_append_rows(conn, args):
    columns, times, rows = read_table(args.csv)
    totals = {"appended": 0, "duplicates": 0, "until_s": None, "rows": None, "batches": 0}
    for start in range(0, len(times), args.batch_rows):
        reply = append_rows(conn, args.experiment, columns, times[start:start + args.batch_rows],
                            rows[start:start + args.batch_rows], table=args.table,
                            source=os.path.basename(args.csv), first_line=2 + start)
        totals["appended"] += reply.appended
        totals["duplicates"] += reply.duplicates
        totals["until_s"] = reply.until_s
        totals["rows"] = reply.rows
        totals["batches"] += 1
    return totals


def command_close_live(conn, args):
    reply = close_live(conn, args.experiment)
    return {"experiment": reply.experiment, "reading_rows": reply.reading_rows,
            "signal_rows": reply.signal_rows, "start_time_s": reply.start_time_s,
            "end_time_s": reply.end_time_s}


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--server", required=True, help="HOST:PORT")
    parser.add_argument("--token", default=os.environ.get("TUNNELSIGHT_TOKEN", ""))
    parser.add_argument("--pb-dir", help="folder holding tunnelsight_pb2.py")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("list")
    dose = sub.add_parser("dose")
    dose.add_argument("experiment")
    dose.add_argument("--route", required=True)
    dose.add_argument("--speed", type=float)
    dose.add_argument("--start", type=float)
    dose.add_argument("--mode", default="")
    dose.add_argument("--activity", default="")
    front = sub.add_parser("front")
    front.add_argument("experiment")
    front.add_argument("--field", default="temperature")
    front.add_argument("--level", type=float, required=True)
    front.add_argument("--every", type=float, default=0.0)
    history = sub.add_parser("history")
    history.add_argument("experiment")
    history.add_argument("--at", required=True, help="x,y,z in metres")
    history.add_argument("--fields", default="temperature")
    history.add_argument("--every", type=float, default=0.0)
    frames = sub.add_parser("keyframes")
    frames.add_argument("experiment")
    frames.add_argument("--fields", default="temperature")
    frames.add_argument("--encoding", default="float32", choices=["float32", "quant16", "quant8"])
    frames.add_argument("--nx", type=int, default=32)
    frames.add_argument("--ny", type=int, default=8)
    frames.add_argument("--nz", type=int, default=8)
    frames.add_argument("--section-x", type=float, help="a cross-section at this x (m) instead of the volume")
    frames.add_argument("--time", type=float, default=0.0)
    frames.add_argument("--play", type=float, help="play at this speed")
    frames.add_argument("--count", type=int, default=3)
    frames.add_argument("--timeout", type=float, default=10.0)
    create = sub.add_parser("create-live")
    create.add_argument("bundle", help="a bundle folder: experiment.toml, sensors.csv (signals.csv's names)")
    create.add_argument("--name", help="the experiment's name instead of experiment.toml's")
    create.add_argument("--late-window", type=float, default=0.0)
    append = sub.add_parser("append-rows")
    append.add_argument("experiment")
    append.add_argument("--csv", required=True, help="readings.csv or signals.csv format")
    append.add_argument("--table", default="readings", choices=["readings", "signals"])
    append.add_argument("--batch-rows", type=int, default=500)
    close = sub.add_parser("close-live")
    close.add_argument("experiment")
    args = parser.parse_args(argv)

    if args.pb_dir:
        sys.path.insert(0, args.pb_dir)
    global pb
    import tunnelsight_pb2 as generated  # noqa: E402 (found through --pb-dir)
    pb = generated

    host, _, port = args.server.rpartition(":")
    try:
        conn = Connection(host, int(port), token=args.token)
        try:
            commands = {"list": command_list, "dose": command_dose, "front": command_front,
                        "history": command_history, "keyframes": command_keyframes,
                        "create-live": command_create_live, "append-rows": command_append_rows,
                        "close-live": command_close_live}
            result = commands[args.command](conn, args)
        finally:
            conn.close()
    except ServerError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except (OSError, ConnectionError, TimeoutError) as e:
        print(f"error: {args.server}: {e}", file=sys.stderr)
        return 1
    print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
