# A field player: go to the ball, avoid obstacles, push the ball toward the opponent goal.
#
# The higher-level behavior "striker" decides from the ball, the laser and the team mates which
# elementary behavior should be active: the robot nearest to the ball attacks (go to the ball,
# then push it toward the opponent goal and kick when aligned), the others keep a supporting
# distance; anything close in front makes it avoid. The mates' ball distances arrive over the
# team blackboard (`mates.ball_distance`, paper 3.5).
dd: 1
name: field_player
doc: Field player of the GMD team; three elementary behaviors coordinated by one higher-level behavior.
platform: gmd-robot
cycle: 0.02
team_size: 4
parameters:
  GAMMA: 0.15         # s, activation time constant
  V_MAX: 1.6          # m/s
  K_W: 3.0            # 1/s, turn gain toward a bearing
  K_V: 1.2            # 1/s, speed per metre of ball distance
  NEAR_BALL: 0.45     # m, close enough to push
  SUPPORT_DIST: 1.5   # m, supporters wait this far from the ball
  OBSTACLE_DIST: 0.45 # m, laser range in the front sector that means an obstacle
  KICK_ALIGN: 0.15    # rad, goal bearing within which the player kicks
  KICK_DIST: 0.38     # m, ball distance at which the kicker reaches the ball
states:
  - {name: ball_distance, class: sensor_var, unit: m, public: true, doc: "distance to the ball, 20 when unseen"}
  - {name: obstacle, class: sensor_var, unit: m, doc: nearest laser echo in the front sector}
  - {name: obstacle_side, class: sensor_var, doc: "+1 when the nearest obstacle is on the right, -1 on the left"}
  - {name: attacker, class: sensor_var, type: bool, public: true, doc: this robot is nearest to the ball in its team}
  - {name: f_go, class: activation}
  - {name: f_push, class: activation}
  - {name: f_avoid, class: activation}
  - {name: a_go, class: activation, init: 1.0}
  - {name: a_push, class: activation}
  - {name: a_avoid, class: activation}
  - {name: u_go, class: target, actuator: u}
  - {name: w_go, class: target, actuator: w}
  - {name: u_push, class: target, actuator: u}
  - {name: w_push, class: target, actuator: w}
  - {name: kick_push, class: target, actuator: kick}
  - {name: u_avoid, class: target, actuator: u}
  - {name: w_avoid, class: target, actuator: w}
processors:
  - name: ball_filter
    kind: sensor_filter
    doc: The ball distance, held at 20 m while the ball is out of sight.
    reads: [ball_seen, ball_dist]
    writes: [ball_distance]
    code: |
      ball_distance = ball_seen ? ball_dist : 20.0;
  - name: team_role
    kind: sensor_filter
    doc: The robot nearest to the ball attacks; ties go to the lower robot id.
    reads: [ball_distance, mates.ball_distance]
    writes: [attacker]
    code: |
      float nearest_mate = min(mates.ball_distance);
      attacker = count(mates.ball_distance) == 0 || ball_distance < nearest_mate;
  - name: obstacle_filter
    kind: sensor_filter
    doc: Nearest echo of the laser within +-30 degrees, and on which side it is.
    reads: [laser]
    writes: [obstacle, obstacle_side]
    code: |
      float nearest = 8.0;
      int at = 90;
      for (int i = 60; i <= 120; i++) {
        if (laser[i] < nearest) {
          nearest = laser[i];
          at = i;
        }
      }
      obstacle = nearest;
      obstacle_side = at < 90 ? 1.0 : -1.0;
  - name: striker
    kind: higher_activation
    level: 1
    behavior: striker
    doc: Chooses among go to ball, push ball and avoid obstacle; exactly one f_i is 1.
    reads: [attacker, ball_distance, obstacle]
    writes: [f_go, f_push, f_avoid]
    code: |
      bool near = ball_distance < NEAR_BALL;
      bool blocked = obstacle < OBSTACLE_DIST && !near;
      f_avoid = blocked ? 1.0 : 0.0;
      f_push = !blocked && near && attacker ? 1.0 : 0.0;
      f_go = 1.0 - f_avoid - f_push;
  - name: go_act
    kind: elementary_activation
    behavior: go_to_ball
    reads: [f_go]
    writes: [a_go]
    code: |
      a_go' = (-a_go + f_go) / GAMMA;
  - name: push_act
    kind: elementary_activation
    behavior: push_ball
    reads: [f_push]
    writes: [a_push]
    code: |
      a_push' = (-a_push + f_push) / GAMMA;
  - name: avoid_act
    kind: elementary_activation
    behavior: avoid
    reads: [f_avoid]
    writes: [a_avoid]
    code: |
      a_avoid' = (-a_avoid + f_avoid) / GAMMA;
  - name: go_to_ball
    kind: elementary_target
    behavior: go_to_ball
    doc: Turn toward the ball and drive; supporters stop at a distance; search by turning when it is unseen.
    reads: [ball_seen, ball_angle, ball_distance, attacker]
    writes: [u_go, w_go]
    code: |
      if (ball_seen) {
        float goal_dist = attacker ? 0.0 : SUPPORT_DIST;
        w_go = K_W * ball_angle;
        u_go = clamp(K_V * (ball_distance - goal_dist), -0.5, V_MAX) * max(cos(ball_angle), 0.0);
      } else {
        u_go = 0.0;
        w_go = 1.5;
      }
  - name: push_ball
    kind: elementary_target
    behavior: push_ball
    doc: Keep the ball in front and curve toward the opponent goal; kick when aligned.
    reads: [ball_angle, ball_distance, goal_opp_seen, goal_opp_angle]
    writes: [u_push, w_push, kick_push]
    code: |
      float aim = goal_opp_seen ? 0.5 * goal_opp_angle : 0.0;
      w_push = K_W * (ball_angle + aim);
      u_push = V_MAX * max(cos(ball_angle), 0.0);
      bool aligned = goal_opp_seen && abs(goal_opp_angle) < KICK_ALIGN && abs(ball_angle) < 0.3;
      kick_push = aligned && ball_distance < KICK_DIST ? 1.0 : 0.0;
  - name: avoid
    kind: elementary_target
    behavior: avoid
    doc: Back off slowly and turn away from the obstacle.
    reads: [obstacle, obstacle_side]
    writes: [u_avoid, w_avoid]
    code: |
      u_avoid = obstacle < 0.3 ? -0.3 : 0.1;
      w_avoid = 2.0 * obstacle_side;
