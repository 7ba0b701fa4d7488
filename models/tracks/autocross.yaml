# FS autocross layout of the project's own making, open, standing start.
# Written by models/tracks/make_tracks.py (see README.md); 547.3 m of centre line.
name: fst-drake autocross
closed: false
width_m: 4.0
start: [0.0, 0.0, 0.0]
start_s_m: 6.0
segments:
- {line: 56.0}
- arc: [12.0, 90.0]
- {line: 30.0}
- slalom: [5, 10.0, 9.0]
- {line: 20.0}
- arc: [15.0, -90.0]
- {line: 40.0}
- arc: [5.5, 180.0]
- {line: 60.0}
- arc: [20.0, 90.0]
- {line: 50.0}
- arc: [11.5, -90.0]
- {line: 25.0}
- arc: [15.0, 90.0]
- {line: 70.0}
finish_s_m: 517.348
