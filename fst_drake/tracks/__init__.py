"""Race tracks: what a lap is driven on (centre line, widths, cones), read from the formats the FS world uses."""
