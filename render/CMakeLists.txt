# Offscreen rendering (OSMesa) arrives with the rendering work; physics never depends on it.
