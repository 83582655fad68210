#!/usr/bin/env python3
"""Make the trimmed FDS test case in fds-model-tunnel/ from the full reference run.

Usage: make_fds_sample.py [SOURCE_DIR]   (default /work/shared/data/fds-model-tunnel)

Keeps from model_tunnel.fds the &HEAD, &MESH, &MISC, &SURF, &VENT and &OBST records, the &DEVC
records of the 58 thermocouples and of the ten lattice devices in LATTICE (O2, CO, CO2,
extinction, visibility), dropping everything else (comments included). Cuts
model_tunnel_devc.csv.gz to the Time column plus those devices' columns, both header rows and all
data rows, copying every cell's text unchanged.
"""
import gzip
import os
import sys

GROUPS = ('&HEAD', '&MESH', '&MISC', '&SURF', '&VENT', '&OBST')
LATTICE = [
    'XO2_x3.1000_y0.2000_z0.2850', 'XO2_x4.1000_y0.2000_z0.1050', 'XO2_x6.1000_y0.2000_z0.2850',
    'XCO_x3.1000_y0.2000_z0.2850', 'XCO_x6.1000_y0.2000_z0.1050',
    'XCO2_x4.1000_y0.2000_z0.2850',
    'K_x4.1000_y0.2000_z0.2850', 'K_x6.1000_y0.2000_z0.1050',
    'VIS_x4.1000_y0.2000_z0.1050', 'VIS_x6.1000_y0.2000_z0.1050',
]


def devc_id(line):
    start = line.index("ID='") + 4
    return line[start:line.index("'", start)]


def main(argv):
    src = argv[1] if len(argv) > 1 else '/work/shared/data/fds-model-tunnel'
    out_dir = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'fds-model-tunnel')
    os.makedirs(out_dir, exist_ok=True)

    kept_lines, ids = [], []
    with open(os.path.join(src, 'model_tunnel.fds')) as f:
        for line in f:
            if line.startswith(GROUPS):
                kept_lines.append(line)
            elif line.startswith('&DEVC'):
                i = devc_id(line)
                if i.startswith('TC_') or i in LATTICE:
                    kept_lines.append(line)
                    ids.append(i)
    kept_lines.append('&TAIL /\n')
    assert sum(i.startswith('TC_') for i in ids) == 58, 'expected 58 thermocouples'
    assert len(ids) == 58 + len(LATTICE), 'a lattice device is missing'
    with open(os.path.join(out_dir, 'model_tunnel.fds'), 'w') as f:
        f.writelines(kept_lines)

    with gzip.open(os.path.join(src, 'model_tunnel_devc.csv.gz'), 'rt') as f:
        rows = [line.rstrip('\n').split(',') for line in f]
    header = [c.strip('"') for c in rows[1]]
    keep = [0] + [header.index(i) for i in ids]
    with open(os.path.join(out_dir, 'model_tunnel_devc.csv'), 'w') as f:
        for r in rows:
            f.write(','.join(r[j] for j in keep) + '\n')
    print('%d devices, %d data rows -> %s' % (len(ids), len(rows) - 2, out_dir))


if __name__ == '__main__':
    sys.exit(main(sys.argv))
