#!/usr/bin/env python3
"""A tunnelsight client in Python, written only from proto/README.md and proto/tunnelsight.proto.

It needs Debian's python3-protobuf and the module protoc generates from proto/tunnelsight.proto
(the build writes it to <build>/python/tunnelsight_pb2.py; or run
`protoc --proto_path=proto --python_out=OUT proto/tunnelsight.proto`). Pass that folder with
--pb-dir or put it on PYTHONPATH.

    tunnelsight_client.py --server 127.0.0.1:7420 list
    tunnelsight_client.py --server 127.0.0.1:7420 dose EXPERIMENT --route route.csv --speed 1.2
    tunnelsight_client.py --server 127.0.0.1:7420 keyframes EXPERIMENT --count 3 --encoding quant8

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
         "start_time_s": e.start_time_s, "end_time_s": e.end_time_s}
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
                        "history": command_history, "keyframes": command_keyframes}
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
