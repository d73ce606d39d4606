// The websocket client of one live run (/ws/runs/NAME; the format is the docstring of
// backend/monitoring/frames.py, the messages Schemas["RunMessage"]): the description, then
// batches of frames, then the end. Frames go into a StateHistory as they arrive; the page hears
// of them at most once per animation frame, so that a run faster than the screen does not freeze
// it. What a message does to the run (describeRun, takeBatch) is pure, and tested without a socket.
import { useCallback, useEffect, useState, useSyncExternalStore } from "react";
import { socketUrl, type Schemas } from "../api";
import { StateHistory, rowsFor } from "./history";
import { robotStates, robotWidth, type TracedState } from "./states";

/** connecting, waiting (for the description), live, ended, closed (other than at the end). */
export type RunStatus = "connecting" | "waiting" | "live" | "ended" | "closed";

/** One robot of a run as the page shows it. */
export interface RunRobot {
  name: string;
  team: string | number | null;
  states: TracedState[];
}

/** What the frames so far say. */
export interface RunCounters {
  /** Frames of the run so far (the newest seq + 1). */
  frames: number;
  /** Frames this client got. */
  received: number;
  /** Frames the service dropped for this client (it read too slowly). */
  droppedTotal: number;
  /** Simulated time of the newest frame. */
  time: number | null;
  /** Seconds from the source's step to this page, newest frame. */
  latency: number | null;
}

export const NO_FRAMES: RunCounters = { frames: 0, received: 0, droppedTotal: 0, time: null, latency: null };

/** How the socket closed other than at the end. */
export interface RunClosed {
  code: number;
  reason: string;
  text: string;
}

/** Why the service closed a run's socket: its code is 4000 + an HTTP status (docs/jobs-and-monitoring.md).
 * closeText("late", 4404, "no live run late") -> "Run late: no live run late (code 4404)." */
export function closeText(name: string, code: number, reason: string): string {
  if (code >= 4000 && code < 5000) {
    const why = reason || `refused with HTTP status ${code - 4000}`;
    return `Run ${name}: ${why} (code ${code}).`;
  }
  return `The connection to run ${name} was lost${reason ? `: ${reason}` : ""} (code ${code}).`;
}

const MESSAGE_TYPES: readonly string[] = ["describe", "frames", "end"];

/** A message of the run socket, or null for text that is not one (the service sends only these). */
export function parseRunMessage(text: string): Schemas["RunMessage"] | null {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return null;
  }
  if (typeof value !== "object" || value === null || !("type" in value)) return null;
  // The service builds every message from its pydantic model (backend/messages.py); the type
  // says which one it is.
  return typeof value.type === "string" && MESSAGE_TYPES.includes(value.type) ? (value as Schemas["RunMessage"]) : null;
}

/** The robots of a description and an empty history sized for them and its cycle. */
export function describeRun(description: Schemas["RunDescription"]): {
  robots: RunRobot[];
  cycle: number | null;
  history: StateHistory;
} {
  const robots = description.robots;
  const cycle = typeof description.cycle === "number" ? description.cycle : null;
  return {
    robots: robots.map((robot, i) => ({
      name: robot.name ?? `robot-${i}`,
      team: robot.team ?? null,
      states: robotStates(robot),
    })),
    cycle,
    history: new StateHistory(robots.map(robotWidth), rowsFor(cycle)),
  };
}

/** The simulated time of the gap row before `frame`, or null for none: frames the service dropped
 * for this page leave a gap in the plots (halfway between the frames on either side), not a
 * straight line across them. */
export function gapBefore(counters: RunCounters, frame: Schemas["Frame"]): number | null {
  if (counters.received === 0 || counters.time === null || frame.seq <= counters.frames) return null;
  return (counters.time + frame.time) / 2;
}

/** Take one batch of frames into `history` (a gap row before each that follows dropped ones);
 * returns the counters after it. `now`: this computer's clock in Unix seconds, for the latency. */
export function takeBatch(history: StateHistory, before: RunCounters, batch: Schemas["RunFrames"], now: number): RunCounters {
  let counters = before;
  for (const frame of batch.frames) {
    const gap = gapBefore(counters, frame);
    if (gap !== null) history.push(gap, null);
    history.push(frame.time, frame.states);
    counters = {
      frames: frame.seq + 1,
      received: counters.received + 1,
      droppedTotal: counters.droppedTotal,
      time: frame.time,
      latency: typeof frame.sent === "number" ? now - frame.sent : counters.latency,
    };
  }
  return { ...counters, droppedTotal: batch.dropped_total };
}

/** One run's socket and what it has said, as an external store for React (subscribe, version). */
export class RunStream {
  readonly name: string;
  private readonly listeners = new Set<() => void>();
  private ws: WebSocket | null = null;
  private pending = 0; // the requested animation frame
  status: RunStatus = "connecting";
  robots: RunRobot[] | null = null; // once described
  cycle: number | null = null;
  history: StateHistory | null = null;
  counters: RunCounters = NO_FRAMES;
  closed: RunClosed | null = null;
  /** Changes told to the page so far. */
  version = 0;

  constructor(name: string) {
    this.name = name;
  }

  /** Hear of every change (at most once per animation frame for frames); returns the unsubscribe. */
  subscribe = (listener: () => void): (() => void) => {
    this.listeners.add(listener);
    return () => {
      this.listeners.delete(listener);
    };
  };

  getVersion = (): number => this.version;

  open(): void {
    const ws = new WebSocket(socketUrl(`/ws/runs/${encodeURIComponent(this.name)}`));
    this.ws = ws;
    ws.onopen = () => {
      if (this.ws === ws) this.set("waiting");
    };
    ws.onmessage = (event: MessageEvent<string>) => {
      if (this.ws === ws) this.receive(event.data);
    };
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

  close(): void {
    const ws = this.ws;
    this.ws = null;
    if (this.pending) cancelAnimationFrame(this.pending);
    this.pending = 0;
    if (ws && ws.readyState <= WebSocket.OPEN) ws.close();
  }

  receive(text: string): void {
    const message = parseRunMessage(text);
    if (message === null) return; // the service sends JSON only; anything else is not ours to show
    switch (message.type) {
      case "describe": {
        const { robots, cycle, history } = describeRun(message.description);
        this.robots = robots;
        this.cycle = cycle;
        this.history = history;
        this.set("live");
        break;
      }
      case "frames":
        if (!this.history) return;
        this.counters = takeBatch(this.history, this.counters, message, Date.now() / 1000);
        this.notify();
        break;
      case "end":
        this.counters = { ...this.counters, frames: Math.max(this.counters.frames, message.frames) };
        this.set("ended");
        break;
    }
  }

  private set(status: RunStatus): void {
    this.status = status;
    this.notify(true);
  }

  private changed(): void {
    this.version += 1;
    for (const listener of this.listeners) listener();
  }

  /** Tell the page at the next animation frame (`now`: at once, for a change of status). */
  private notify(now = false): void {
    if (now) {
      if (this.pending) cancelAnimationFrame(this.pending);
      this.pending = 0;
      this.changed();
      return;
    }
    if (this.pending) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = 0;
      this.changed();
    });
  }
}

/**
 * The live stream of run `name` while the component is mounted: [stream, reconnect]. The
 * component renders again at each change (at most once per animation frame); `stream.version`
 * counts them. Reconnecting makes a new stream (and socket) for the same run.
 */
export function useRunStream(name: string): [RunStream, () => void] {
  const [stream, setStream] = useState(() => new RunStream(name));
  if (stream.name !== name) setStream(new RunStream(name)); // another run: a stream of its own
  useEffect(() => {
    stream.open();
    return () => {
      stream.close();
    };
  }, [stream]);
  useSyncExternalStore(stream.subscribe, stream.getVersion);
  const reconnect = useCallback(() => {
    setStream((s) => new RunStream(s.name));
  }, []);
  return [stream, reconnect];
}
