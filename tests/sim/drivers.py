"""Plain controllers that drive the simulator in tests (they follow sim.teams.Controller)."""

import math


class Constant:
    """Commands the same u, w, kick every cycle."""

    monitor = {"states": [{"name": "u"}, {"name": "w"}]}

    def __init__(self, u=0.0, w=0.0, kick=0.0):
        self.u, self.w, self.kick = u, w, kick
        self.resets = 0

    def reset(self):
        self.resets += 1

    def step(self, sensors, mates):
        return {"u": self.u, "w": self.w, "kick": self.kick}

    def public(self):
        return {}

    def trace(self):
        return [self.u, self.w]


class Recorder(Constant):
    """Stands still, publishes its robot id and a counter, and keeps what it saw of its mates."""

    def __init__(self):
        super().__init__()
        self.count = 0
        self.robot_id = -1  # known from the first sensor reading on
        self.seen = []

    def step(self, sensors, mates):
        self.robot_id = sensors["robot_id"]
        self.seen.append({k: list(v) for k, v in (mates or {}).items()})
        self.count += 1
        return super().step(sensors, mates)

    def public(self):
        return {"id": float(self.robot_id), "count": float(self.count)}


class Faulty(Constant):
    """Fails at a given cycle: raises, commands NaN, or has a NaN state."""

    def __init__(self, at, how):
        super().__init__(u=0.5)
        self.at, self.how, self.n = at, how, 0

    def step(self, sensors, mates):
        self.n += 1
        if self.n > self.at and self.how == "raise":
            raise ZeroDivisionError("division by zero in processor keep_goal")
        if self.n > self.at and self.how == "nan-u":
            return {"u": math.nan, "w": 0.0, "kick": 0.0}
        return super().step(sensors, mates)

    def trace(self):
        return [math.nan if self.n > self.at and self.how == "nan-state" else 0.5, 0.0]


class Kicker(Constant):
    """Drives at the ball and presses the kicker once it is close."""

    def __init__(self):
        super().__init__(u=1.0)

    def step(self, sensors, mates):
        close = sensors["ball_seen"] and sensors["ball_dist"] < 0.45
        return {"u": 1.0, "w": 0.0, "kick": 1.0 if close else 0.0}
