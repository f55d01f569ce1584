#!/usr/bin/env python3
"""Writes the bad-input corpus tests/bad_inputs/ and its manifest expected.toml.

    python3 tools/make_bad_inputs.py          # rewrites tests/bad_inputs/ (standard library only)

C3D cases: the script first writes a small valid C3D itself (Intel processor, float storage, two
3-D points, 8 analog channels, one type-2 or type-4 force plate; layout from the public C3D user
guide), then corrupts one field of it per case. Text cases (URDF, CSV, trial, segments) are written
literally. Each case has an entry in expected.toml: the file, the parser that reads it, the error
variant it must return (as printed first by `{:?}`: the variant of the outermost error enum, then
the inner one if any) and a substring its message must contain (the file, line, key, joint,
parameter or byte offset that locates the problem). crates/copzmp/tests/bad_inputs.rs runs them.
"""
import math
import os
import shutil
import struct

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "bad_inputs")
CASES = []  # (path relative to ROOT, parser, variant, substring)


def case(rel, parser, variant, contains, data):
    path = os.path.join(ROOT, rel)
    if data is None:  # a path that must not exist
        CASES.append((rel, parser, variant, contains))
        return
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    CASES.append((rel, parser, variant, contains))


# ---------------------------------------------------------------- C3D
def i16(v):
    return struct.pack("<h", v)


def f32(v):
    return struct.pack("<f", v)


CAL = [1.0 if r == c else 0.0 for c in range(6) for r in range(6)]


def entries(plate_type=2, channel=None, cal=None, corners=None, used_plates=1):
    """Parameter entries (group id, name, kind, dims, values) of the valid file."""
    n_ch = 6
    e = [
        (-1, "POINT", None, [], []),
        (1, "USED", 2, [], [2]),
        (1, "SCALE", 4, [], [-0.1]),
        (1, "RATE", 4, [], [50.0]),
        (1, "UNITS", -1, [2], b"mm"),
        (-2, "ANALOG", None, [], []),
        (2, "USED", 2, [], [8]),
        (2, "SCALE", 4, [8], [-0.5] * 8),
        (2, "OFFSET", 2, [8], [0] * 8),
        (2, "GEN_SCALE", 4, [], [1.0]),
        (2, "RATE", 4, [], [100.0]),
        (-3, "FORCE_PLATFORM", None, [], []),
        (3, "USED", 2, [], [used_plates]),
        (3, "TYPE", 2, [1], [plate_type]),
        (3, "CORNERS", 4, [3, 4, 1], corners or [400, 0, 0, 0, 0, 0, 0, 600, 0, 400, 600, 0]),
        (3, "ORIGIN", 4, [3, 1], [1.5, -2.0, 40.0]),
        (3, "CHANNEL", 2, [n_ch, 1], channel or list(range(1, n_ch + 1))),
        (3, "ZERO", 2, [2], [1, 2]),
    ]
    if cal is not None:
        e.append((3, "CAL_MATRIX", 4, cal[0], cal[1]))
    return e


def c3d(ents=None, frames=10, points=2, analog_per_frame=16, spf=2, scale=-0.1, rate=50.0,
        proc=84):
    """A C3D file; the header fields and the parameter list can be overridden."""
    params = bytearray([1, 0x50, 0, proc])
    for g, name, kind, dims, vals in ents if ents is not None else entries():
        body = bytearray()
        if g > 0:
            if kind == 2:
                data = b"".join(i16(v) for v in vals)
            elif kind == 4:
                data = b"".join(f32(v) for v in vals)
            else:
                data = bytes(vals)
            body += struct.pack("<bB", kind, len(dims)) + bytes(dims) + data
        body += b"\x00"  # description length
        params += struct.pack("<Bb", len(name), g) + name.encode() + i16(2 + len(body)) + body
    params += b"\x00\x00"
    nblocks = (len(params) + 511) // 512
    params[2] = nblocks
    params += b"\x00" * (nblocks * 512 - len(params))
    header = bytearray(512)
    header[0], header[1] = 2, 0x50
    for word, b in [(2, i16(points)), (3, i16(analog_per_frame)), (4, i16(1)), (5, i16(frames)),
                    (6, i16(10)), (7, f32(scale)), (9, i16(2 + nblocks)), (10, i16(spf)),
                    (11, f32(rate))]:
        header[2 * (word - 1):2 * (word - 1) + len(b)] = b
    out = bytearray(header) + params
    for fr in range(frames):
        for p in range(points):
            out += f32(10.0 * fr + p) + f32(-5.0) + f32(100.0 + p) + f32(3.0)
        for k in range(spf):
            for c in range(analog_per_frame // max(spf, 1)):
                v = -600.0 if c == 2 and fr >= 2 else float((fr * 31 + c * 17) % 50 - 25)
                out += f32(v)
    out += b"\x00" * (-len(out) % 512)
    return bytes(out)


def c3d_cases():
    valid = c3d()
    data_start = 512 * (2 + valid[512 + 2])  # first byte after the parameter blocks
    pstart = 512
    # Header and pointers.
    case("c3d/empty.c3d", "c3d", "Truncated", "header block", b"")
    case("c3d/truncated_header.c3d", "c3d", "Truncated", "header block", valid[:300])
    case("c3d/not_c3d_key.c3d", "c3d", "NotC3d", "0x51", bytes([2, 0x51]) + valid[2:])
    case("c3d/param_pointer_zero.c3d", "c3d", "BadPointer", "parameter section",
         bytes([0]) + valid[1:])
    case("c3d/param_pointer_past_end.c3d", "c3d", "BadPointer", "block 200",
         bytes([200]) + valid[1:])
    b = bytearray(valid)
    b[pstart + 2] = 250
    case("c3d/param_blocks_past_end.c3d", "c3d", "AbsurdCount", "parameter blocks", bytes(b))
    b = bytearray(valid)
    b[pstart + 3] = 99
    case("c3d/bad_processor.c3d", "c3d", "UnknownProcessor", "offset 515", bytes(b))
    b = bytearray(valid)
    b[16:18] = i16(30000)  # header word 9: data block
    case("c3d/data_pointer_past_end.c3d", "c3d", "BadPointer", "data section", bytes(b))
    case("c3d/truncated_data.c3d", "c3d", "Truncated", "data section", valid[:data_start + 100])
    # Absurd counts from the header.
    b = bytearray(valid)
    b[2:4] = i16(32000)
    case("c3d/absurd_point_count.c3d", "c3d", "Truncated", "frames × frame size", bytes(b))
    b = bytearray(valid)
    b[8:10] = struct.pack("<H", 65535)
    case("c3d/absurd_frame_count.c3d", "c3d", "Truncated", "frames × frame size", bytes(b))
    b = bytearray(valid)
    b[4:6] = i16(30000)
    case("c3d/absurd_analog_count.c3d", "c3d", "Truncated", "frames × frame size", bytes(b))
    b = bytearray(valid)
    b[4:6] = i16(30001)  # not a multiple of ANALOG:USED = 8
    case("c3d/analog_count_not_multiple.c3d", "c3d", "AbsurdCount", "ANALOG:USED", bytes(b))
    b = bytearray(valid)
    b[6:8] = i16(20)  # first frame after the last (10)
    case("c3d/last_frame_before_first.c3d", "c3d", "AbsurdCount", "first frame 20", bytes(b))
    # Parameter section.
    b = bytearray(valid)
    b[pstart + 4 + 2 + 5:pstart + 4 + 2 + 5 + 2] = i16(30000)  # POINT group's offset to next
    case("c3d/param_offset_past_section.c3d", "c3d", "BadEntry", "POINT", bytes(b))
    ents = entries()
    ents[1] = (1, "USED", 7, [], [2])  # unknown type code 7
    case("c3d/param_bad_type.c3d", "c3d", "BadEntry", "USED", c3d(ents))
    ents = entries()
    ents[7] = (2, "SCALE", 4, [200, 200], [-0.5] * 8)  # dims claim 40 000 values
    case("c3d/param_dims_too_large.c3d", "c3d", "BadEntry", "SCALE", c3d(ents))
    ents = entries()
    ents[7] = (2, "SCALE", 4, [3], [-0.5] * 3)  # 3 scales for 8 channels
    case("c3d/analog_scale_too_short.c3d", "c3d", "BadParameter", "ANALOG:SCALE", c3d(ents))
    # Force plates.
    case("c3d/unsupported_plate_type.c3d", "c3d", "UnsupportedPlateType", "plate type 9",
         c3d(entries(plate_type=9)))
    case("c3d/channel_out_of_range.c3d", "c3d", "BadParameter", "FORCE_PLATFORM:CHANNEL",
         c3d(entries(channel=[1, 2, 3, 4, 5, 40])))
    case("c3d/channel_zero.c3d", "c3d", "BadParameter", "FORCE_PLATFORM:CHANNEL",
         c3d(entries(channel=[0, 2, 3, 4, 5, 6])))
    case("c3d/cal_matrix_wrong_size.c3d", "c3d", "BadParameter", "FORCE_PLATFORM:CAL_MATRIX",
         c3d(entries(plate_type=4, cal=([5, 5, 1], [1.0] * 25))))
    case("c3d/cal_matrix_missing.c3d", "c3d", "MissingParameter", "CAL_MATRIX",
         c3d(entries(plate_type=4)))
    case("c3d/plates_used_more_than_types.c3d", "c3d", "BadParameter", "FORCE_PLATFORM",
         c3d(entries(used_plates=3)))
    case("c3d/nan_corners.c3d", "c3d", "Plate", "force plate 1",
         c3d(entries(corners=[math.nan] * 12)))
    case("c3d/degenerate_corners.c3d", "c3d", "Plate", "force plate 1",
         c3d(entries(corners=[0.0] * 12)))
    # Every rate unusable (header NaN, POINT:RATE NaN, ANALOG:RATE NaN): the sample times would
    # be NaN. Found by this corpus; the reader used to accept it.
    nan_rates = [(g, n, k, d, [math.nan]) if n == "RATE" else (g, n, k, d, v)
                 for g, n, k, d, v in entries()]
    case("c3d/nan_rates.c3d", "c3d", "BadParameter", "ANALOG:RATE", c3d(nan_rates, rate=math.nan))


# ---------------------------------------------------------------- URDF
INERTIAL = '<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>'


def urdf(body):
    return f'<?xml version="1.0"?>\n<robot name="bad">\n{body}\n</robot>\n'


def link(name, inertial=INERTIAL):
    return f'  <link name="{name}">{inertial}</link>'


def joint(name, parent, child, kind="revolute", extra='<axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>'):
    return (f'  <joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'{extra}</joint>')


def urdf_cases():
    case("urdf/malformed_xml.urdf", "urdf", "Urdf", "malformed_xml.urdf",
         '<robot name="x"><link name="a">\n<inertial><mass value="1"/>\n</robot')
    case("urdf/empty_robot.urdf", "urdf", "", "empty_robot.urdf", urdf(""))
    case("urdf/not_xml.urdf", "urdf", "Urdf", "not_xml.urdf", "this is not a robot\n")
    case("urdf/missing_inertial.urdf", "urdf", "", "thigh",
         urdf(link("base") + "\n" + '  <link name="thigh"/>' + "\n" + joint("hip", "base", "thigh")))
    case("urdf/two_parents.urdf", "urdf", "TwoParents", "foot",
         urdf("\n".join([link("base"), link("a"), link("foot"), joint("j1", "base", "a"),
                         joint("j2", "base", "foot"), joint("j3", "a", "foot")])))
    case("urdf/loop.urdf", "urdf", "", "bad",
         urdf("\n".join([link("a"), link("b"), joint("j1", "a", "b"), joint("j2", "b", "a")])))
    case("urdf/unknown_joint_type.urdf", "urdf", "", "wobbly",
         urdf("\n".join([link("base"), link("a"), joint("j1", "base", "a", kind="wobbly")])))
    case("urdf/unknown_link.urdf", "urdf", "UnknownLink", "ghost",
         urdf("\n".join([link("base"), link("a"), joint("j1", "base", "ghost")])))
    case("urdf/nan_mass.urdf", "urdf", "", "a",
         urdf("\n".join([link("base"), link("a", INERTIAL.replace('value="1"', 'value="NaN"')),
                         joint("j1", "base", "a")])))
    case("urdf/inf_origin.urdf", "urdf", "NonFinite", "j1",
         urdf("\n".join([link("base"), link("a"),
                         joint("j1", "base", "a", extra='<origin xyz="0 inf 0"/><axis xyz="0 1 0"/>'
                               '<limit lower="-1" upper="1" effort="1" velocity="1"/>')])))
    case("urdf/not_positive_definite.urdf", "urdf", "", "a",
         urdf("\n".join([link("base"), link("a", INERTIAL.replace('ixx="0.01"', 'ixx="-0.5"')),
                         joint("j1", "base", "a")])))
    case("urdf/negative_mass.urdf", "urdf", "", "a",
         urdf("\n".join([link("base"), link("a", INERTIAL.replace('value="1"', 'value="-2"')),
                         joint("j1", "base", "a")])))
    case("urdf/zero_axis.urdf", "urdf", "ZeroAxis", "j1",
         urdf("\n".join([link("base"), link("a"),
                         joint("j1", "base", "a", extra='<axis xyz="0 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>')])))
    case("urdf/two_roots.urdf", "urdf", "", "b", urdf("\n".join([link("a"), link("b")])))
    case("urdf/duplicate_name.urdf", "urdf", "", "a",
         urdf("\n".join([link("base"), link("a"), link("a"), joint("j1", "base", "a")])))
    case("urdf/mimic_unknown_leader.urdf", "urdf", "", "nobody",
         urdf("\n".join([link("base"), link("a"),
                         joint("j1", "base", "a", extra='<axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="nobody"/>')])))


# ---------------------------------------------------------------- CSV
def csv_cases():
    case("csv/empty.csv", "table", "Empty", "empty.csv", "")
    case("csv/ragged_row.csv", "table", "RaggedRow", "ragged_row.csv:3", "time,hip\n0,0.1\n0.01\n")
    case("csv/text_in_number.csv", "table", "NotANumber", "text_in_number.csv:3",
         "time,hip\n0,0.1\n0.01,abc\n")
    case("csv/duplicated_header.csv", "table", "", "hip", "time,hip,hip\n0,0.1,0.2\n")
    case("csv/empty_header.csv", "table", "", "column 1", "time,,hip\n0,0.1,0.2\n")
    case("csv/too_many_columns.csv", "table", "TooManyColumns", "too_many_columns.csv:1",
         ",".join(f"c{i}" for i in range(10_001)) + "\n")
    # 10 000 distinct columns (the most accepted), then a short row. Found by `fuzz.sh` (table
    # target, a >1 s timeout): the duplicate-name check of the header was quadratic.
    case("csv/max_columns_ragged.csv", "table", "RaggedRow", "max_columns_ragged.csv:2",
         ",".join(f"c{i}" for i in range(10_000)) + "\n0,0,0\n")
    case("csv/non_monotonic_time.csv", "table_time", "", "time",
         "time,hip\n0,0.1\n0.02,0.2\n0.01,0.3\n")
    case("csv/repeated_time.csv", "table_time", "", "time", "time,hip\n0,0.1\n0,0.2\n0.01,0.3\n")
    case("csv/nan_time.csv", "table_time", "", "time", "time,hip\n0,0.1\nNaN,0.2\n0.02,0.3\n")
    case("csv/missing_time.csv", "table_time", "MissingColumn", "time", "t,hip\n0,0.1\n0.01,0.2\n")
    case("csv/invalid_utf8.csv", "table", "", "invalid_utf8.csv", b"time,hip\n0,\xff\xfe\n")
    case("csv/unterminated_quote.csv", "table", "", "unterminated_quote.csv",
         'time,hip\n0,"0.1\n0.01,0.2\n')
    # Motion files for the one-joint leg model (fixed base).
    case("csv/motion_unknown_joint.csv", "motion", "", "knee", "time,hip,knee\n0,0,0\n0.01,0,0\n0.02,0,0\n")
    case("csv/motion_missing_joint.csv", "motion", "", "hip", "time,ankle\n0,0\n0.01,0\n0.02,0\n")
    case("csv/motion_missing_time.csv", "motion", "", "time", "hip\n0\n0.1\n0.2\n")
    case("csv/motion_partial_base.csv", "motion_floating", "", "base",
         "time,base.x,hip\n0,0,0\n0.01,0,0\n0.02,0,0\n")
    case("csv/motion_zero_quaternion.csv", "motion_floating", "", "motion_zero_quaternion.csv:3",
         "time,base.x,base.y,base.z,base.qw,base.qx,base.qy,base.qz,hip\n"
         "0,0,0,1,1,0,0,0,0\n0.01,0,0,1,0,0,0,0,0\n0.02,0,0,1,1,0,0,0,0\n0.03,0,0,1,1,0,0,0,0\n")
    case("csv/motion_decreasing_time.csv", "motion", "", "time",
         "time,hip\n0,0\n0.02,0\n0.01,0\n")
    case("csv/motion_huge_number.csv", "motion", "", "hip", "time,hip\n0,0\n0.01,1e999\n0.02,0\n")


# ---------------------------------------------------------------- trial TOML
def trial_cases():
    contact = ('[[contact]]\nname = "{name}"\nsurface = "{surface}"\nfootprint = {fp}\n'
               'sensor = {{ kind = "{kind}", file = "truth.csv" }}\n')
    square = "[[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]]"
    floor = '[[surface]]\nname = "floor"\npoint = [0, 0, 0]\nnormal = {normal}\n'
    ok_contact = contact.format(name="left", surface="floor", fp=square, kind="world_wrench")
    case("trial/syntax_error.toml", "trial", "Syntax", "syntax_error.toml:2:",
         '[model]\nurdf = \n')
    case("trial/unknown_key.toml", "trial", "Syntax", "unknown_key.toml:2:",
         '[trial]\ncolour = "red"\n')
    case("trial/model_without_motion.toml", "trial", "", "motion",
         '[model]\nurdf = "robot.urdf"\n' + ok_contact)
    case("trial/model_without_file.toml", "trial", "", "model",
         '[model]\nfloating_base = true\n[motion]\nfile = "m.csv"\n' + ok_contact)
    case("trial/empty_path.toml", "trial", "Invalid", "model.urdf",
         '[model]\nurdf = " "\n[motion]\nfile = "m.csv"\n' + ok_contact)
    case("trial/wrong_type.toml", "trial", "Syntax", "wrong_type.toml:2:", "[trial]\nname = 3\n")
    case("trial/zero_normal.toml", "trial", "Invalid", "surface[0]",
         floor.format(normal="[0, 0, 0]") + ok_contact)
    case("trial/nan_normal.toml", "trial", "Invalid", "surface[0]",
         floor.format(normal="[nan, 0, 1]") + ok_contact)
    case("trial/footprint_two_points.toml", "trial", "Invalid", "contact[0].footprint",
         contact.format(name="left", surface="floor", fp="[[0, 0], [0.1, 0]]", kind="world_wrench"))
    case("trial/unknown_surface.toml", "trial", "Invalid", "stairs",
         floor.format(normal="[0, 0, 1]")
         + contact.format(name="left", surface="stairs", fp=square, kind="world_wrench"))
    case("trial/unknown_sensor_kind.toml", "trial", "Invalid", "telepathy",
         contact.format(name="left", surface="floor", fp=square, kind="telepathy"))
    case("trial/duplicate_contact.toml", "trial", "Invalid", "left", ok_contact + ok_contact)
    case("trial/negative_threshold.toml", "trial", "Invalid", "trial.min_normal_force",
         "[trial]\nmin_normal_force = -5\n" + ok_contact)
    case("trial/nan_gravity.toml", "trial", "Invalid", "trial.gravity",
         "[trial]\ngravity = [0, 0, nan]\n" + ok_contact)
    case("trial/name_is_a_path.toml", "trial", "Invalid", "trial.name",
         '[trial]\nname = "../../etc"\n' + ok_contact)
    case("trial/not_utf8.toml", "trial", "Io", "not_utf8.toml", b'[trial]\nname = "\xff\xfe"\n')
    case("trial/no_such_dir/missing.toml", "trial", "Io", "missing.toml", None)


LEG_URDF = """<robot name="leg">
  <link name="base"><inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="foot"><inertial><origin xyz="0 0 -0.2"/><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hip" type="revolute"><parent link="base"/><child link="foot"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
</robot>
"""


def recording_cases():
    """Trials that parse but whose files do not fit them (read by analysis::sources::Recording).

    Valid support files live in recording/data/ (not cases themselves)."""
    data = os.path.join(ROOT, "recording", "data")
    os.makedirs(data, exist_ok=True)
    times = [0.01 * k for k in range(6)]
    files = {
        "leg.urdf": LEG_URDF,
        "motion.csv": "time,base.x,base.y,base.z,base.qw,base.qx,base.qy,base.qz,hip\n"
        + "".join(f"{t:.2f},0,0,0.3,1,0,0,0,0\n" for t in times),
        "truth.csv": "time,left.fx,left.fy,left.fz,left.mx,left.my,left.mz\n"
        + "".join(f"{t:.2f},0,0,29.4,0,0,0\n" for t in times),
        "truth_shifted.csv": "time,left.fx,left.fy,left.fz,left.mx,left.my,left.mz\n"
        + "".join(f"{t + 0.005:.3f},0,0,29.4,0,0,0\n" for t in times),
    }
    for name, text in files.items():
        with open(os.path.join(data, name), "w") as f:
            f.write(text)

    def trial(urdf="data/leg.urdf", motion="data/motion.csv", link="foot", sensor="data/truth.csv",
              columns="left"):
        return (f'[model]\nurdf = "{urdf}"\n[motion]\nfile = "{motion}"\n'
                f'[[contact]]\nname = "left"\nlink = "{link}"\n'
                f'sensor = {{ kind = "world_wrench", file = "{sensor}", columns = "{columns}" }}\n')

    case("recording/missing_urdf.toml", "recording", "", "nope.urdf", trial(urdf="data/nope.urdf"))
    case("recording/bad_urdf.toml", "recording", "Model", "loop.urdf", trial(urdf="../urdf/loop.urdf"))
    case("recording/missing_motion.toml", "recording", "", "nope.csv", trial(motion="data/nope.csv"))
    case("recording/motion_is_a_sensor_file.toml", "recording", "", "truth.csv",
         trial(motion="data/truth.csv"))
    case("recording/unknown_link.toml", "recording", "UnknownLink", "ghost_sole", trial(link="ghost_sole"))
    case("recording/missing_sensor_file.toml", "recording", "", "nope.csv", trial(sensor="data/nope.csv"))
    case("recording/missing_sensor_column.toml", "recording", "MissingColumn", "right.fx",
         trial(columns="right"))
    case("recording/time_mismatch.toml", "recording", "TimeMismatch", "truth_shifted.csv",
         trial(sensor="data/truth_shifted.csv"))


def segments_cases():
    seg = '[[segment]]\nname = "{n}"\nmass = {m}\ninertia = [{i}]\n'
    good_i = "0.1, 0.1, 0.1, 0, 0, 0"
    case("segments/syntax_error.toml", "segments", "Toml", "syntax_error.toml:1", "[[segment]\n")
    case("segments/unknown_top_key.toml", "segments", "Toml", "unknown_top_key.toml:1:1", "title = 'x'\n")
    case("segments/no_segment.toml", "segments", "", "no_segment.toml", "# nothing\n")
    case("segments/negative_mass.toml", "segments", "BadSegment", "thigh",
         seg.format(n="thigh", m=-1, i=good_i))
    case("segments/inertia_five_values.toml", "segments", "InertiaLength", "5 values",
         seg.format(n="thigh", m=1, i="0.1, 0.1, 0.1, 0, 0"))
    case("segments/not_positive_definite.toml", "segments", "BadSegment", "positive definite",
         seg.format(n="shank", m=1, i="0.1, -0.1, 0.1, 0, 0, 0"))
    case("segments/triangle_inequality.toml", "segments", "BadSegment", "triangle",
         seg.format(n="shank", m=1, i="0.01, 0.01, 1, 0, 0, 0"))
    case("segments/duplicate_name.toml", "segments", "", "thigh",
         seg.format(n="thigh", m=1, i=good_i) + seg.format(n="thigh", m=1, i=good_i))
    case("segments/unknown_key.toml", "segments", "", "colour",
         seg.format(n="thigh", m=1, i=good_i) + 'colour = "red"\n')
    case("segments/nan_mass.toml", "segments", "BadSegment", "thigh",
         seg.format(n="thigh", m="nan", i=good_i))


def stance_cases():
    good = ('[stance]\ncom_height = 0.9\n[[contact]]\nname = "left"\nposition = [0, 0.1, 0]\n'
            'half_length = 0.1\nhalf_width = 0.05\nfriction = 0.7\n')
    case("stance/syntax_error.toml", "stance", "Toml", "syntax_error.toml", "[stance\n")
    case("stance/unknown_key.toml", "stance", "Toml", "unknown_key.toml", good.replace("friction", "frition"))
    case("stance/no_contact.toml", "stance", "Invalid", "no [[contact]]", "[stance]\ncom_height = 0.9\n")
    case("stance/no_com.toml", "stance", "Invalid", "pendular area needs", good.replace("com_height = 0.9\n", ""))
    case("stance/both_shapes.toml", "stance", "Invalid", "`left`", good + "vertices = [[0, 0]]\n")
    case("stance/zero_quaternion.toml", "stance", "Invalid", "orientation", good + "orientation = [0, 0, 0, 0]\n")
    case("stance/negative_friction.toml", "stance", "Invalid", "`left`", good.replace("0.7", "-0.7"))
    case("stance/bad_area.toml", "stance", "Invalid", "area", good.replace("[stance]\n", '[stance]\narea = "huge"\n'))


def main():
    if os.path.isdir(ROOT):
        shutil.rmtree(ROOT)
    os.makedirs(ROOT)
    c3d_cases()
    urdf_cases()
    csv_cases()
    trial_cases()
    recording_cases()
    segments_cases()
    stance_cases()
    with open(os.path.join(ROOT, "expected.toml"), "w") as f:
        f.write("# Written by tools/make_bad_inputs.py; run by crates/copzmp/tests/bad_inputs.rs.\n"
                "# parser: how the file is read; variant: the error variant (empty: any error);\n"
                "# contains: a substring the error message must contain.\n")
        for rel, parser, variant, contains in CASES:
            f.write(f'\n[[case]]\nfile = "{rel}"\nparser = "{parser}"\nvariant = "{variant}"\n'
                    f'contains = "{contains}"\n')
    print(f"{len(CASES)} cases in {ROOT}")


if __name__ == "__main__":
    main()
