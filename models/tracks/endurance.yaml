# FS endurance layout of the project's own making, a closed loop driven with flying laps.
# Written by models/tracks/make_tracks.py (see README.md); 439.2 m of centre line.
name: fst-drake endurance
closed: true
width_m: 4.0
start: [0.0, 0.0, 0.0]
segments:
- {line: 63.5}
- arc: [18.0, 90.0]
- {line: 50.0}
- arc: [11.5, -90.0]
- {line: 30.0}
- arc: [6.0, 180.0]
- {line: 40.0}
- slalom: [5, 10.0, 9.0]
- {line: 20.0}
- arc: [15.0, 90.0]
- {line: 64.5}
- arc: [12.0, 90.0]
