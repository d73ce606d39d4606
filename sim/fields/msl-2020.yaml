# RoboCup mid-size league field of about 2020: 18 x 12 m playing area, goals 2.4 m wide and 0.6 m deep.
# The modern field has no walls; the simulator closes the area 1 m behind the lines so that the ball
# stays in play (there is no throw-in rule here). Coordinates as in msl-2000.yaml.
name: msl-2020
length: 18.0
width: 12.0
walls:
  - [-10.0, 7.0, 10.0, 7.0]
  - [-10.0, -7.0, 10.0, -7.0]
  - [-10.0, -7.0, -10.0, 7.0]
  - [10.0, -7.0, 10.0, 7.0]
goals:
  - {name: blue, defended_by: blue, line_x: -9.0, width: 2.4, depth: 0.6, colour: "#1f4fd8"}
  - {name: yellow, defended_by: yellow, line_x: 9.0, width: 2.4, depth: 0.6, colour: "#f2c500"}
post_radius: 0.0625
neutral_points: [[0.0, 0.0], [-3.0, 3.0], [-3.0, -3.0], [3.0, 3.0], [3.0, -3.0], [-6.0, 0.0], [6.0, 0.0]]
lines:
  segments:
    - [-9.0, 6.0, 9.0, 6.0]
    - [-9.0, -6.0, 9.0, -6.0]
    - [-9.0, -6.0, -9.0, 6.0]
    - [9.0, -6.0, 9.0, 6.0]
    - [0.0, -6.0, 0.0, 6.0]
    - [-9.0, -3.25, -6.75, -3.25]
    - [-6.75, -3.25, -6.75, 3.25]
    - [-6.75, 3.25, -9.0, 3.25]
    - [9.0, -3.25, 6.75, -3.25]
    - [6.75, -3.25, 6.75, 3.25]
    - [6.75, 3.25, 9.0, 3.25]
  circles:
    - [0.0, 0.0, 2.0]
colours:
  carpet: "#2e7d32"
  lines: "#ffffff"
  walls: "#808080"
  ball: "#ff7f00"
