# The baseline keeper: it stands still in the middle of its goal. The paper's goal keeper
# (goalkeeper.yaml) is measured against it on sim/scenarios/penalty.yaml.
dd: 1
name: standing_keeper
doc: A keeper that stands still where it starts; the baseline of the penalty benchmark.
platform: gmd-robot
states:
  - {name: a_stand, class: activation, init: 1.0}
  - {name: u_stand, class: target, actuator: u}
  - {name: w_stand, class: target, actuator: w}
processors:
  - name: stand_act
    kind: elementary_activation
    behavior: stand
    writes: [a_stand]
    code: |
      a_stand = 1.0;
  - name: stand
    kind: elementary_target
    behavior: stand
    writes: [u_stand, w_stand]
    code: |
      u_stand = 0.0;
      w_stand = 0.0;
