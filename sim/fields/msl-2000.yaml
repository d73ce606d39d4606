# RoboCup mid-size league field of the year 2000: walled, 9 x 5 m, goals 2 m wide and 0.6 m deep.
# Coordinates: origin at the centre, x toward the yellow goal, y to the left of x; metres.
name: msl-2000
length: 9.0
width: 5.0
# Outer walls as segments [x1, y1, x2, y2], open at the goal mouths.
walls:
  - [-4.5, 2.5, 4.5, 2.5]
  - [-4.5, -2.5, 4.5, -2.5]
  - [-4.5, 1.0, -4.5, 2.5]
  - [-4.5, -2.5, -4.5, -1.0]
  - [4.5, 1.0, 4.5, 2.5]
  - [4.5, -2.5, 4.5, -1.0]
# The goal line at x = line_x; the goal box extends `depth` beyond it (away from the centre).
goals:
  - {name: blue, defended_by: blue, line_x: -4.5, width: 2.0, depth: 0.6, colour: "#1f4fd8"}
  - {name: yellow, defended_by: yellow, line_x: 4.5, width: 2.0, depth: 0.6, colour: "#f2c500"}
post_radius: 0.05
# Where a stuck ball is put back into play: the nearest of these.
neutral_points: [[0.0, 0.0], [-2.25, 1.5], [-2.25, -1.5], [2.25, 1.5], [2.25, -1.5]]
# Markings for the viewer: segments [x1, y1, x2, y2] and circles [x, y, r].
lines:
  segments:
    - [0.0, -2.5, 0.0, 2.5]
    - [-4.5, -1.5, -3.9, -1.5]
    - [-3.9, -1.5, -3.9, 1.5]
    - [-3.9, 1.5, -4.5, 1.5]
    - [4.5, -1.5, 3.9, -1.5]
    - [3.9, -1.5, 3.9, 1.5]
    - [3.9, 1.5, 4.5, 1.5]
  circles:
    - [0.0, 0.0, 0.6]
colours:
  carpet: "#2e7d32"
  lines: "#ffffff"
  walls: "#ffffff"
  ball: "#ff7f00"
