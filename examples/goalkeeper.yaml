# The goal keeper of the GMD RoboCup team (paper, section 6).
#
# Three elementary behaviors, avoid obstacle, home and keep goal, with activation dynamics
# gamma a_i' = -a_i + f_i. A finite state machine (the higher-level behavior "goalie") sets the
# f_i with sum f_i = 1: a goal corner reached -> avoid obstacle; knocked out of position -> home;
# else keep goal. Keep goal drives along the goal line with u proportional to the ball bearing
# theta and steers with w = -h phi - (y - y_r) u sin(phi)/phi, so that
# V = (phi^2 + (y - y_r)^2) / 2 does not increase. phi and y - y_r come from two infrared
# sensors on the right side of the robot, which faces along the goal line with its right side
# toward the back wall of its goal.
dd: 1
name: goalkeeper
doc: The paper's goal keeper, a Dual Dynamics behavior system of three elementary behaviors.
platform: gmd-robot
cycle: 0.02
parameters:
  GAMMA: 0.1          # s, time constant of the activation dynamics
  H: 2.0              # 1/s, heading gain h of the keep-goal law
  K_U: 1.5            # m/s per rad, linear velocity per rad of ball bearing
  U_MAX: 1.5          # m/s
  IR_BASE: 0.2        # m, distance between infrared sensors 6 and 7 along the body
  IR_OFFSET: 0.229    # m, from the robot centre to the side sensors
  Y_REF: 1.05         # m, wanted distance from the back wall of the goal to the robot centre
  CORNER_DIST: 0.5    # m, a side reading below this is the field wall beside the goal: a corner
  LOST_DIST: 1.15     # m, a side reading above this means the wall is out of sight
  DISPLACED_DY: 0.35  # m, beyond this distance from the line the keeper goes home
  DISPLACED_PHI: 0.6  # rad, beyond this heading error the keeper goes home
  HOME_TOL: 0.08      # m, home is reached within this distance
  K_HOME: 1.2         # 1/s
  K_TURN: 3.0         # 1/s
states:
  - {name: phi, class: sensor_var, unit: rad, doc: heading against the goal line (counter-clockwise positive)}
  - {name: dy, class: sensor_var, unit: m, doc: "y - y_r, distance from the wanted line"}
  - {name: theta, class: sensor_var, unit: rad, doc: ball bearing against the normal of the goal line}
  - {name: corner_ahead, class: sensor_var, type: bool, doc: the front side sensor sees the wall beside the goal}
  - {name: corner_behind, class: sensor_var, type: bool, doc: the rear side sensor sees the wall beside the goal}
  - {name: displaced, class: sensor_var, type: bool, doc: the keeper is out of its position in front of the goal}
  - {name: home_dist, class: sensor_var, unit: m, doc: odometric distance to the start pose}
  - {name: home_bearing, class: sensor_var, unit: rad, doc: bearing of the start pose in the robot frame}
  - {name: home_heading, class: sensor_var, unit: rad, doc: heading error against the start heading}
  - {name: f_keep, class: activation, doc: target activation of keep goal}
  - {name: f_avoid, class: activation, doc: target activation of avoid obstacle}
  - {name: f_home, class: activation, doc: target activation of home}
  - {name: a_keep, class: activation, init: 1.0, public: true, doc: activation of keep goal}
  - {name: a_avoid, class: activation, doc: activation of avoid obstacle}
  - {name: a_home, class: activation, doc: activation of home}
  - {name: u_keep, class: target, actuator: u, unit: m/s}
  - {name: w_keep, class: target, actuator: w, unit: rad/s}
  - {name: u_avoid, class: target, actuator: u, unit: m/s}
  - {name: w_avoid, class: target, actuator: w, unit: rad/s}
  - {name: u_home, class: target, actuator: u, unit: m/s}
  - {name: w_home, class: target, actuator: w, unit: rad/s}
processors:
  - name: goal_line
    kind: sensor_filter
    doc: Heading and distance from the back wall of the goal, from infrared sensors 6 and 7.
    reads: [ir]
    writes: [phi, dy, corner_ahead, corner_behind]
    code: |
      phi = atan2(ir[6] - ir[7], IR_BASE);
      dy = 0.5 * (ir[6] + ir[7]) * cos(phi) + IR_OFFSET - Y_REF;
      corner_ahead = ir[6] < CORNER_DIST;
      corner_behind = ir[7] < CORNER_DIST;
  - name: ball_bearing
    kind: sensor_filter
    doc: The ball bearing against the normal of the goal line (the robot's left); 0 when the ball is unseen.
    reads: [ball_seen, ball_angle, phi]
    writes: [theta]
    code: |
      theta = ball_seen ? wrap_angle(PI / 2 - ball_angle - phi) : 0.0;
  - name: position
    kind: sensor_filter
    doc: Whether the keeper lost its place in front of the goal.
    reads: [ir, dy, phi, corner_ahead, corner_behind]
    writes: [displaced]
    code: |
      bool wall_lost = ir[6] > LOST_DIST && ir[7] > LOST_DIST;
      bool on_line = abs(dy) < DISPLACED_DY && abs(phi) < DISPLACED_PHI;
      displaced = wall_lost || (!on_line && !corner_ahead && !corner_behind);
  - name: odometry_home
    kind: sensor_filter
    doc: Where the start pose lies, from odometry (the keeper starts at home).
    reads: [odo_x, odo_y, odo_phi]
    writes: [home_dist, home_bearing, home_heading]
    code: |
      float dx = -odo_x;
      float dyo = -odo_y;
      home_dist = sqrt(dx * dx + dyo * dyo);
      home_bearing = wrap_angle(atan2(dyo, dx) - odo_phi);
      home_heading = wrap_angle(odo_phi);
  - name: goalie
    kind: higher_activation
    level: 1
    behavior: goalie
    doc: >
      The finite state machine of the paper: keep goal (0), avoid obstacle (1) at a corner, home (2)
      when knocked out of position. Exactly one f_i is 1.
    reads: [corner_ahead, corner_behind, displaced, theta, home_dist, home_heading]
    writes: [f_keep, f_avoid, f_home]
    code: |
      static int mode = 0;
      bool blocked = (corner_ahead && theta > 0.0) || (corner_behind && theta < 0.0);
      if (mode == 0) {
        if (displaced) { mode = 2; } else if (blocked) { mode = 1; }
      } else if (mode == 1) {
        if (displaced && !corner_ahead && !corner_behind) { mode = 2; } else if (!blocked) { mode = 0; }
      } else {
        if (home_dist < HOME_TOL && abs(home_heading) < 0.1) { mode = 0; }
      }
      f_keep = mode == 0 ? 1.0 : 0.0;
      f_avoid = mode == 1 ? 1.0 : 0.0;
      f_home = mode == 2 ? 1.0 : 0.0;
  - name: keep_goal_act
    kind: elementary_activation
    behavior: keep_goal
    reads: [f_keep]
    writes: [a_keep]
    code: |
      a_keep' = (-a_keep + f_keep) / GAMMA;
  - name: avoid_act
    kind: elementary_activation
    behavior: avoid_obstacle
    reads: [f_avoid]
    writes: [a_avoid]
    code: |
      a_avoid' = (-a_avoid + f_avoid) / GAMMA;
  - name: home_act
    kind: elementary_activation
    behavior: home
    reads: [f_home]
    writes: [a_home]
    code: |
      a_home' = (-a_home + f_home) / GAMMA;
  - name: keep_goal
    kind: elementary_target
    behavior: keep_goal
    doc: The Lyapunov steering law of section 6; sinc(phi) = sin(phi)/phi is defined at 0.
    reads: [theta, phi, dy]
    writes: [u_keep, w_keep]
    code: |
      u_keep = clamp(K_U * theta, -U_MAX, U_MAX);
      w_keep = -H * phi - dy * u_keep * sinc(phi);
  - name: avoid_obstacle
    kind: elementary_target
    behavior: avoid_obstacle
    doc: At a corner the keeper stops.
    reads: []
    writes: [u_avoid, w_avoid]
    code: |
      u_avoid = 0.0;
      w_avoid = 0.0;
  - name: home
    kind: elementary_target
    behavior: home
    doc: Turn toward the start pose, drive there, then turn to the start heading.
    reads: [home_dist, home_bearing, home_heading]
    writes: [u_home, w_home]
    code: |
      if (home_dist > HOME_TOL) {
        w_home = K_TURN * home_bearing;
        u_home = abs(home_bearing) < 0.5 ? clamp(K_HOME * home_dist, 0.0, U_MAX) : 0.0;
      } else {
        u_home = 0.0;
        w_home = -K_TURN * home_heading;
      }
layout:
  goal_line: [80, 60]
  ball_bearing: [80, 180]
  position: [80, 300]
  odometry_home: [80, 420]
  goalie: [340, 200]
  keep_goal_act: [600, 80]
  avoid_act: [600, 200]
  home_act: [600, 320]
  keep_goal: [860, 80]
  avoid_obstacle: [860, 200]
  home: [860, 320]
