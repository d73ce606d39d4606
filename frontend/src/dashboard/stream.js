// The websocket client of one live run (/ws/runs/NAME; the format is the docstring of
// backend/monitoring/frames.py): the description, then batches of frames, then the end.
// Frames go into a StateHistory as they arrive; the page hears of them at most once per
// animation frame, so that a run faster than the screen does not freeze it.
import { useCallback, useEffect, useState } from "react";
import { socketUrl } from "../api";
import { StateHistory, rowsFor } from "./history";
import { robotStates, robotWidth } from "./states";

/** Why the service closed a run's socket: its code is 4000 + an HTTP status (docs/jobs-and-monitoring.md). */
export function closeText(name, code, reason) {
  if (code >= 4000 && code < 5000) {
    const why = reason || `refused with HTTP status ${code - 4000}`;
    return `Run ${name}: ${why} (code ${code}).`;
  }
  return `The connection to run ${name} was lost${reason ? `: ${reason}` : ""} (code ${code}).`;
}

export class RunStream {
  constructor(name, onChange) {
    this.name = name;
    this.onChange = onChange;
    this.status = "connecting"; // connecting, waiting (for the description), live, ended, closed
    this.robots = null; // [{name, team, states}] once described
    this.cycle = null;
    this.history = null;
    this.frames = 0; // frames of the run so far (the newest seq + 1)
    this.received = 0; // frames this client got
    this.droppedTotal = 0; // frames the service dropped for this client (it read too slowly)
    this.time = null; // simulated time of the newest frame
    this.latency = null; // seconds from the source's step to this page, newest frame
    this.closed = null; // {code, reason, text} when the socket closed other than at the end
    this.pending = 0; // the requested animation frame
    this.version = 0; // changes told to the page so far
  }

  open() {
    const ws = (this.ws = new WebSocket(socketUrl(`/ws/runs/${encodeURIComponent(this.name)}`)));
    ws.onopen = () => this.set("waiting");
    ws.onmessage = (event) => this.receive(event.data);
    ws.onclose = (event) => {
      if (this.ws !== ws) return;
      if (this.status !== "ended") {
        const text = closeText(this.name, event.code, event.reason);
        this.closed = { code: event.code, reason: event.reason, text };
        this.status = "closed";
      }
      this.notify(true);
    };
  }

  close() {
    const ws = this.ws;
    this.ws = null;
    if (this.pending) cancelAnimationFrame(this.pending);
    this.pending = 0;
    if (ws && ws.readyState <= WebSocket.OPEN) ws.close();
  }

  receive(text) {
    let message;
    try {
      message = JSON.parse(text);
    } catch {
      return; // the service sends JSON only; anything else is not ours to show
    }
    if (message.type === "describe") this.describe(message.description);
    else if (message.type === "frames") this.take(message);
    else if (message.type === "end") {
      this.frames = Math.max(this.frames, message.frames ?? 0);
      this.set("ended");
    }
  }

  describe(description) {
    const robots = Array.isArray(description?.robots) ? description.robots : [];
    this.cycle = typeof description?.cycle === "number" ? description.cycle : null;
    this.robots = robots.map((robot, i) => ({
      name: String(robot?.name ?? `robot-${i}`),
      team: robot?.team ?? null,
      states: robotStates(robot),
    }));
    this.history = new StateHistory(robots.map(robotWidth), rowsFor(this.cycle));
    this.set("live");
  }

  take(batch) {
    if (!this.history) return;
    for (const frame of batch.frames || []) {
      // frames the service dropped for this page leave a gap in the plots, not a straight line
      if (this.received && frame.seq > this.frames) this.history.push((this.time + frame.time) / 2, null);
      this.history.push(frame.time, frame.states);
      this.frames = frame.seq + 1;
      this.time = frame.time;
      if (typeof frame.sent === "number") this.latency = Date.now() / 1000 - frame.sent;
      this.received += 1;
    }
    this.droppedTotal = batch.dropped_total ?? this.droppedTotal;
    this.notify();
  }

  set(status) {
    this.status = status;
    this.notify(true);
  }

  /** Tell the page at the next animation frame (`now`: at once, for a change of status). */
  notify(now = false) {
    if (now) {
      if (this.pending) cancelAnimationFrame(this.pending);
      this.pending = 0;
      this.onChange();
      return;
    }
    if (this.pending) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = 0;
      this.onChange();
    });
  }
}

/**
 * The live stream of run `name` while the component is mounted: [stream, reconnect]. The
 * component renders again at each change (at most once per animation frame); `stream.version`
 * counts them.
 */
export function useRunStream(name) {
  const [attempt, setAttempt] = useState(0);
  const [stream, setStream] = useState(null);
  const [, setVersion] = useState(0);
  useEffect(() => {
    const made = new RunStream(name, () => {
      made.version += 1;
      setVersion((v) => v + 1);
    });
    setStream(made);
    made.open();
    return () => made.close();
  }, [name, attempt]);
  const reconnect = useCallback(() => setAttempt((a) => a + 1), []);
  return [stream, reconnect];
}
