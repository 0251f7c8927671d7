#!/usr/bin/env python3
"""Writes the seed corpus of every harness into tests/fuzz/corpus/<harness>/ (committed; run
again after changing a record layout). YAML seeds are the shipped files and one broken variant
per error class; message seeds are short, meaningful streams in the harnesses' record layouts."""
import math
import os
import pathlib
import struct
import zlib

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
CORPUS = HERE / "corpus"
NAN, INF = math.nan, math.inf


def write(harness, name, data):
    d = CORPUS / harness
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def yaml_seeds():
    config = (ROOT / "deploy/config/paper_experiment.yaml").read_text()
    variants = {
        "shipped.yaml": config,
        "hogan.yaml": config.replace("law: pd", "law: hogan"),
        "ideal.yaml": config.replace("profile: rig", "profile: ideal"),
        "syntax.yaml": config.replace("  h_s: 0.0025", "  h_s: [0.0025"),
        "unknown_key.yaml": config.replace("    Kp: [600, 600]", "    Kpp: [600, 600]"),
        "wrong_type.yaml": config.replace("  h_s: 0.0025", "  h_s: fast"),
        "out_of_range.yaml": config.replace("  substeps: 20", "  substeps: 0"),
        "eq33.yaml": config.replace("    Kv: [60, 60]", "    Kv: [1, 1]"),
    }
    for name, text in variants.items():
        write("fuzz_system_config", name, text)
    qos = (ROOT / "deploy/config/qos.yaml").read_text()
    for name, text in {
        "shipped.yaml": qos,
        "syntax.yaml": qos.replace("{reliable: false, history: 1}", "{reliable: false, history: 1", 1),
        "unknown_key.yaml": qos.replace("history: 1,", "histroy: 1,", 1),
        "wrong_type.yaml": qos.replace("reliable: false", "reliable: maybe", 1),
        "out_of_range.yaml": qos.replace("deadline_periods: 2", "deadline_periods: -2"),
    }.items():
        write("fuzz_qos_config", name, text)
    for p in ("ideal", "rig"):
        write("fuzz_plant_profile", p + ".yaml", (ROOT / f"sim/profiles/{p}.yaml").read_text())
    rig = (ROOT / "sim/profiles/rig.yaml").read_text()
    write("fuzz_plant_profile", "negative_scale.yaml",
          rig.replace("inertia_scale: [1.04, 1.04]", "inertia_scale: [-1.04, 1.04]"))
    write("fuzz_plant_profile", "short_noise.yaml",
          rig.replace("noise_std: [0.025, 0.025, 0.05,", "noise_std: [0.025,"))


# fuzz_joint_command: Cycle = 6 doubles, 2 int64, uint32, 4 uint8
def cycle_jc(tau, seq_off=0, stamp_off=0, delay=300_000, got=1, source=0, rearm=0, step=0,
             q=(0.1, -0.1), qd=(0.0, 0.0)):
    return struct.pack("<6dqqI4B", *q, *qd, *tau, seq_off, stamp_off, delay, got, source, rearm,
                       step)


def joint_command_seeds():
    ok = [cycle_jc((10.0 * math.sin(k / 10), 1.0)) for k in range(20)]
    write("fuzz_joint_command", "valid", b"".join(ok))
    write("fuzz_joint_command", "nan", b"".join(ok[:4] + [cycle_jc((NAN, 0.0))] * 6 + ok[:4]))
    write("fuzz_joint_command", "huge", b"".join(ok[:4] + [cycle_jc((1e6, -1e6))] * 6))
    write("fuzz_joint_command", "inf", b"".join(ok[:2] + [cycle_jc((INF, -INF))] * 5))
    write("fuzz_joint_command", "stale", b"".join(ok[:4] + [cycle_jc((1.0, 0.1), delay=50_000_000)] * 6))
    write("fuzz_joint_command", "repeat", b"".join(ok[:4] + [cycle_jc((1.0, 0.1), seq_off=-3)] * 6))
    write("fuzz_joint_command", "rogue", b"".join(ok[:4] + [cycle_jc((1.0, 0.1), source=1)] * 6))
    write("fuzz_joint_command", "missed_rearm",
          b"".join(ok[:4] + [cycle_jc((0, 0), got=0)] * 6 + [cycle_jc((1.0, 0.1), rearm=1)] + ok[:4]))


# fuzz_controller_inputs: law byte, then Cycle = 12 doubles, 2 floats, int8, 3 uint8
def cycle_ci(q, qd, f, x, xd, xdd, ages=(0.0, 0.0), step=1, in_range=1, rearm=0):
    return struct.pack("<12d2fb3B", *q, *qd, *f, *x, *xd, *xdd, *ages, step, in_range, rearm, 0)


def controller_seeds():
    # Free motion near the start of eq. (26): q = (5°, −5°), setpoint at the end effector.
    q = (math.radians(5), math.radians(-5))
    l1, l2 = 0.45, 0.68
    x = (l1 * math.cos(q[0]) + l2 * math.cos(q[0] + q[1]), l1 * math.sin(q[0]) + l2 * math.sin(q[0] + q[1]))
    free = [cycle_ci(q, (0.01 * k, 0), (0, 0), x, (0, 0.01), (0, 0)) for k in range(20)]
    contact = [cycle_ci(q, (0, 0), (15.0, 0.5), (x[0] + 0.01, x[1]), (0, 0), (0, 0)) for _ in range(20)]
    for law in range(3):
        write("fuzz_controller_inputs", f"free_law{law}", bytes([law]) + b"".join(free))
    write("fuzz_controller_inputs", "contact", bytes([0]) + b"".join(contact))
    write("fuzz_controller_inputs", "nan_joint", bytes([1]) + b"".join(
        free[:3] + [cycle_ci((NAN, 0), (0, 0), (0, 0), x, (0, 0), (0, 0))] * 4 + free[:3]))
    write("fuzz_controller_inputs", "inf_wrench", bytes([0]) + b"".join(
        free[:3] + [cycle_ci(q, (0, 0), (INF, 0), x, (0, 0), (0, 0))] * 4))
    write("fuzz_controller_inputs", "nan_setpoint", bytes([2]) + b"".join(
        free[:3] + [cycle_ci(q, (0, 0), (0, 0), x, (0, 0), (NAN, 0))] * 4))
    write("fuzz_controller_inputs", "backwards", bytes([0]) + b"".join(
        free[:3] + [cycle_ci(q, (0, 0), (0, 0), x, (0, 0), (0, 0), step=-2)] * 4))
    write("fuzz_controller_inputs", "stale_out_of_range", bytes([0]) + b"".join(
        free[:3] + [cycle_ci(q, (0, 0), (200, 0), x, (0, 0), (0, 0), ages=(12.0, 0), in_range=0)] * 4
        + [cycle_ci(q, (0, 0), (0, 0), x, (0, 0), (0, 0), rearm=1)] + free[:3]))


# fuzz_plant_io: option byte, then Sample = kind, has_velocity, 6 pad, 6 doubles
def sample(kind, values, has_velocity=0):
    v = list(values) + [0.0] * (6 - len(values))
    return struct.pack("<2B6x6d", kind, has_velocity, *v)


def plant_io_seeds():
    cycle = [sample(2, (1.5, -0.8, 3.0, 0.05, -0.03, 0.02)),
             sample(1, (0.0873, -0.0873, 0.0, 0.0), 0),
             sample(0, (20.0, 1.0))]
    write("fuzz_plant_io", "valid", bytes([0]) + b"".join(cycle * 8))
    write("fuzz_plant_io", "filtered_nan_encoder", bytes([1 | (2 << 1)]) + b"".join(
        cycle * 2 + [sample(1, (NAN, 0.0))] + cycle * 2))
    write("fuzz_plant_io", "nan_torque", bytes([0]) + b"".join(cycle + [sample(0, (NAN, INF))] * 3))
    write("fuzz_plant_io", "huge_torque", bytes([0]) + b"".join(cycle + [sample(0, (1e300, -1e300))] * 3))
    write("fuzz_plant_io", "bad_wrench", bytes([3 << 1]) + b"".join(
        [sample(2, (NAN, 0, 0, 0, 0, 0)), sample(2, (1e308, -1e308, 0, 0, 0, 0))] + cycle * 2))
    write("fuzz_plant_io", "encoder_velocity", bytes([0]) + b"".join(
        [sample(1, (0.1, 0.2, 1.0, -1.0), 1), sample(1, (0.1, 0.2, INF, 0.0), 1)] + cycle))


def mode_seeds():
    for name, text in {
        "run_all": "*\n1\njoint_io\njoint_io\n2\nrun command received\n310.5\n920.1\n1800\n",
        "stop_self": "joint_io\n2\njoint_io\nplant\n1\ntask finished\n0\n0\n0\n",
        "foreign": "plant\n1\njoint_io\nimpedance_controller\n3\n"
                   "safe stop at t=3.0000 s: stale Wrench or CartesianSetpoint\n1\n2\n3\n",
        "safe_stop": "*\n7\njoint_io\njoint_io\n3\n"
                     "safe stop at t=3.0025 s (cycle 1201): commands missed their deadline\n1\n2\n3\n",
        "rogue": "*\n1\njoint_io\nquote\"name\n9\nsafe stop at t=nan s\nnan\n-1\ninf\n",
    }.items():
        write("fuzz_mode_diagnostics", name, text)


# fuzz_mcap_reader, fuzz_mcap_recover: small MCAP files (https://mcap.dev/spec) with
# uncompressed, CRC-checked chunks, written here so that the seeds need no C++ build.
MCAP_MAGIC = b"\x89MCAP0\r\n"


def mcap_record(opcode, content):
    return struct.pack("<BQ", opcode, len(content)) + content


def mcap_string(s):
    b = s.encode()
    return struct.pack("<I", len(b)) + b


def mcap_map(m):
    body = b"".join(mcap_string(k) + mcap_string(v) for k, v in m.items())
    return struct.pack("<I", len(body)) + body


def mcap_file(chunks, messages_per_chunk=4, finalised=True):
    out = MCAP_MAGIC + mcap_record(1, mcap_string("") + mcap_string("make_seeds"))
    out += mcap_record(3, struct.pack("<H", 1) + mcap_string("imp_msgs::JointState") +
                       mcap_string("omgidl") + mcap_string("module m {};"))
    for channel, topic in ((0, "imp/joint_state"), (1, "imp/other")):
        out += mcap_record(4, struct.pack("<HH", channel, 1) + mcap_string(topic) +
                           mcap_string("cdr") + mcap_map({"qos": "reliable"}))
    n = 0
    for _ in range(chunks):
        records = b""
        for _ in range(messages_per_chunk):
            payload = bytes((n * 31 + k) & 0xFF for k in range(8 + n % 9))
            records += mcap_record(5, struct.pack("<HIQQ", n % 2, n // 2, 10**9 + 10**6 * n,
                                                  10**9 + n) + payload)
            n += 1
        content = struct.pack("<QQQI", 10**9, 10**9 + 10**6 * n, len(records),
                              zlib.crc32(records)) + mcap_string("") + \
            struct.pack("<Q", len(records)) + records
        out += mcap_record(6, content)
    out += mcap_record(12, mcap_string("lost_samples") + mcap_map({"imp/joint_state": "0"}))
    if not finalised:
        return out
    out += mcap_record(15, struct.pack("<I", zlib.crc32(out)))
    out += mcap_record(2, struct.pack("<QQI", 0, 0, 0))
    return out + MCAP_MAGIC


def mcap_seeds():
    whole = mcap_file(6)
    damaged = bytearray(whole)
    damaged[len(whole) // 2] ^= 0x5A  # inside a middle chunk
    for harness in ("fuzz_mcap_reader", "fuzz_mcap_recover"):
        write(harness, "finalised", whole)
        write(harness, "one_chunk", mcap_file(1, 2))
        write(harness, "cut", whole[: len(whole) * 2 // 3])
        write(harness, "unfinalised", mcap_file(3, finalised=False))
        write(harness, "damaged_chunk", bytes(damaged))


def rdt_record(rdt, ft, status=0, counts=(0, 0, 0, 0, 0, 0)):
    return struct.pack(">III6i", rdt, ft, status, *counts)


def rdt_seeds():
    """fuzz_rdt_record: option byte, then (length byte, datagram) pairs."""
    def stream(*datagrams):
        return b"".join(bytes([len(d)]) + d for d in datagrams)
    ok = [rdt_record(i, 100 + i, 0, (1000000, -1, -2000000, 1500, -250, 0)) for i in range(1, 9)]
    write("fuzz_rdt_record", "ordered", bytes([0]) + stream(*ok))
    write("fuzz_rdt_record", "lost_dup_late", bytes([0]) + stream(ok[0], ok[2], ok[2], ok[1], ok[5]))
    write("fuzz_rdt_record", "status_error", bytes([0]) + stream(
        ok[0], rdt_record(2, 102, 0x80000000), rdt_record(3, 103, 0x00000001), ok[3]))
    write("fuzz_rdt_record", "restart", bytes([3 << 1]) + stream(*ok, rdt_record(1, 0), rdt_record(2, 1)))
    write("fuzz_rdt_record", "wrap", bytes([1]) + stream(
        rdt_record(0xFFFFFFFE, 0xFFFFFFFF), rdt_record(0xFFFFFFFF, 0), rdt_record(0, 1)))
    write("fuzz_rdt_record", "extremes", bytes([0]) + stream(
        rdt_record(1, 1, 0, (2**31 - 1, -2**31, 0, 2**31 - 1, -2**31, 1))))
    write("fuzz_rdt_record", "bad_lengths", bytes([0]) + stream(ok[0][:35], ok[1] + b"\0", b"", ok[2]))


def ws_frame(opcode, payload, fin=True, key=b"\x37\xfa\x21\x3d"):
    """A masked client frame (RFC 6455 §5.2)."""
    n = len(payload)
    head = bytes([(0x80 if fin else 0) | opcode])
    if n < 126:
        head += bytes([0x80 | n])
    elif n <= 0xFFFF:
        head += bytes([0x80 | 126]) + struct.pack(">H", n)
    else:
        head += bytes([0x80 | 127]) + struct.pack(">Q", n)
    return head + key + bytes(b ^ key[i % 4] for i, b in enumerate(payload))


def live_seeds():
    upgrade = (b"GET / HTTP/1.1\r\nHost: 127.0.0.1:8765\r\nUpgrade: websocket\r\n"
               b"Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
               b"Sec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n")
    sub = b'{"op":"subscribe","subscriptions":[{"id":1,"channelId":1},{"id":2,"channelId":5}]}'
    unsub = b'{"op":"unsubscribe","subscriptionIds":[1]}'
    write("fuzz_live_protocol", "session", upgrade + ws_frame(1, sub) + ws_frame(9, b"ping") +
          ws_frame(1, unsub) + ws_frame(8, b"\x03\xe8bye"))
    write("fuzz_live_protocol", "fragments", upgrade + ws_frame(1, sub[:10], fin=False) +
          ws_frame(9, b"") + ws_frame(0, sub[10:]))
    write("fuzz_live_protocol", "page_get", b"GET /live.js HTTP/1.1\r\nHost: x\r\n\r\n")
    write("fuzz_live_protocol", "bad_op", upgrade + ws_frame(1, b'{"op":"advertise","channels":[]}'))
    write("fuzz_live_protocol", "long_frame", upgrade + ws_frame(2, bytes(300)))
    write("fuzz_live_protocol", "op_only", sub)


def crc_framed(body):
    return body + struct.pack("<I", zlib.crc32(body))


def image_input(seq, echo=0, status=0x0003, counts=(0, 0), velocities=(0, 0)):
    return crc_framed(struct.pack("<HBBIIQiiiiHH", 0x4950, 1, 1, seq, echo, seq * 2500000,
                                  *counts, *velocities, status, 0))


def image_output(seq, echo, torques=(0, 0), control=1):
    return crc_framed(struct.pack("<HBBIIiiHH", 0x4950, 1, 2, seq, echo, *torques, control, 0))


def process_image_seeds():
    """fuzz_process_image: (length byte, datagram) pairs, input and output frames mixed."""
    def stream(*datagrams):
        return b"".join(bytes([len(d)]) + d for d in datagrams)
    ok = [image_input(i, i - 1, 0x0003, (1000 * i, -i)) for i in range(1, 7)]
    write("fuzz_process_image", "ordered", stream(*ok))
    write("fuzz_process_image", "answered", stream(
        image_output(1, 0, control=3), ok[0], image_output(2, 1, (1500000, -250000)), ok[1],
        image_output(3, 2, (2**31 - 1, -2**31))))
    write("fuzz_process_image", "lost_late", stream(ok[0], ok[2], ok[2], ok[1], ok[5]))
    write("fuzz_process_image", "wrap_restart", stream(
        image_input(0xFFFFFFFE), image_input(0xFFFFFFFF), image_input(0), image_input(5000),
        image_input(1)))
    write("fuzz_process_image", "faults", stream(
        image_input(1, status=0x0004), image_input(2, status=0x0008), image_input(3, status=0x0070),
        image_input(4, status=0x0080, velocities=(-7, 7))))
    write("fuzz_process_image", "bad", stream(ok[0][:43], ok[1] + b"\0", b"",
                                              ok[2][:40] + b"\0\0\0\0"))


if __name__ == "__main__":
    yaml_seeds()
    joint_command_seeds()
    controller_seeds()
    plant_io_seeds()
    mode_seeds()
    mcap_seeds()
    rdt_seeds()
    live_seeds()
    process_image_seeds()
    print("seeds in", os.path.relpath(CORPUS, ROOT))
