# The GMD RoboCup mid-size robot (2000): the "textual sensor configuration file" of the paper (3.4).
# Adding a sensor, an actuator or a function is adding an entry here and a wrapper per target.
# Angles are in radians, counter-clockwise positive; the robot frame has x forward, y to the left.
dd_platform: 1
name: gmd-robot
doc: >
  Differential-drive soccer robot of the GMD team: a round body, a kicker at the front,
  eight infrared distance sensors, a 180 degree laser scanner, a colour vision system that
  reports ball, goals and the nearest robot, odometry and a bumper ring.
body:
  radius: 0.25          # m
  max_speed: 2.0        # m/s, |u|
  max_accel: 3.0        # m/s^2
  max_turn: 6.0         # rad/s, |w|
  max_turn_accel: 20.0  # rad/s^2
  kick_speed: 5.0       # m/s given to a ball in front of the kicker when kick > 0.5
  kick_reach: 0.12      # m in front of the body within which the kicker hits the ball
sensors:
  - name: ir
    type: float[8]
    unit: m
    range: [0.04, 1.2]
    doc: infrared distance sensors; a reading of 1.2 means nothing within range
    sim:
      noise: 0.005      # standard deviation, m
      # mounting poses [x, y, angle] in the robot frame. 6 and 7 look to the right, 0.2 m apart,
      # so that a straight wall on the right gives the heading and the distance (paper section 6).
      mounts:
        - [0.25, 0.0, 0.0]          # 0 front
        - [0.18, 0.18, 0.7854]      # 1 front-left
        - [0.0, 0.25, 1.5708]       # 2 left
        - [-0.18, 0.18, 2.3562]     # 3 back-left
        - [-0.25, 0.0, 3.1416]      # 4 back
        - [0.18, -0.18, -0.7854]    # 5 front-right
        - [0.1, -0.229, -1.5708]    # 6 right, front
        - [-0.1, -0.229, -1.5708]   # 7 right, rear
  - name: laser
    type: float[181]
    unit: m
    range: [0.0, 8.0]
    doc: laser range scanner, beam i at angle (i - 90) degrees in the robot frame; 8.0 means no echo
    sim: {fov: 3.14159265358979, max_range: 8.0, noise: 0.01, mount: [0.2, 0.0, 0.0]}
  - name: ball_seen
    type: bool
    doc: the vision system sees the ball
    # The vision system (ball, goals, robots): an omnidirectional camera, it sees all around
    # (fov is the half angle), so that a keeper driving along its goal line sees the ball.
    sim: {fov: 3.14159265358979, max_dist: 9.0, angle_noise: 0.02, dist_noise: 0.03, dropout: 0.03}
  - {name: ball_angle, type: float, unit: rad, range: [-3.1416, 3.1416], doc: bearing theta of the ball in the robot frame}
  - {name: ball_dist, type: float, unit: m, range: [0.0, 20.0], doc: distance from the robot centre to the ball}
  - {name: goal_opp_seen, type: bool, doc: the opponent goal is in view}
  - {name: goal_opp_angle, type: float, unit: rad, range: [-3.1416, 3.1416], doc: bearing of the opponent goal centre}
  - {name: goal_opp_dist, type: float, unit: m, range: [0.0, 20.0], doc: distance to the opponent goal centre}
  - {name: goal_own_seen, type: bool, doc: the own goal is in view}
  - {name: goal_own_angle, type: float, unit: rad, range: [-3.1416, 3.1416], doc: bearing of the own goal centre}
  - {name: goal_own_dist, type: float, unit: m, range: [0.0, 20.0], doc: distance to the own goal centre}
  - {name: robot_seen, type: bool, doc: another robot is in view}
  - {name: robot_angle, type: float, unit: rad, range: [-3.1416, 3.1416], doc: bearing of the nearest robot in view}
  - {name: robot_dist, type: float, unit: m, range: [0.0, 20.0], doc: distance to the nearest robot in view}
  - {name: odo_x, type: float, unit: m, range: [-20.0, 20.0], doc: odometry x in the start frame (drifts)}
  - {name: odo_y, type: float, unit: m, range: [-20.0, 20.0], doc: odometry y in the start frame (drifts)}
  - {name: odo_phi, type: float, unit: rad, range: [-3.1416, 3.1416], doc: odometry heading in the start frame (drifts)}
  - {name: bumper, type: bool, doc: the bumper ring touches something}
  - {name: robot_id, type: int, range: [0, 15], doc: this robot's number in its team}
actuators:
  - {name: u, type: float, unit: m/s, range: [-2.0, 2.0], doc: linear velocity}
  - {name: w, type: float, unit: rad/s, range: [-6.0, 6.0], doc: angular velocity}
  - {name: kick, type: float, unit: "1", range: [0.0, 1.0], doc: the kicker fires while kick > 0.5}
functions:
  - name: wrap_angle
    params: [float]
    returns: float
    doc: the angle brought into [-pi, pi] (IEEE remainder by 2 pi)
    python: wrap_angle
    cpp: dd_platform::wrap_angle
  - name: deadband
    params: [float, float]
    returns: float
    doc: deadband(x, d) is 0 where |x| <= d, else x
    python: deadband
    cpp: dd_platform::deadband
# The wrappers: one file per target beside this one, named here. Code generation copies them.
implementations:
  python: gmd-robot/platform_ext.py
  cpp: gmd-robot/platform_ext.hpp
