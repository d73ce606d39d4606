// The live validation client of /ws/models/{id}/live (docs/jobs-and-monitoring.md): the whole
// draft after a structural change, one processor's code while typing (debounced), each with a
// `seq`; only the answer to the latest message counts. A dropped connection is opened again and
// gets the whole draft first, since the server's draft of a new connection is the head revision.
import { useEffect, useRef, useState, type RefObject } from "react";
import { socketUrl, type Schemas } from "../api";
import type { ModelDocument } from "./document";
import { namesIn, refusalInWords } from "./wording";

const DEBOUNCE_MS = 150;
const RETRY_MS = [250, 500, 1000, 2000, 4000];

/** How the connection stands; "refused": the server said no (close code 4000 + HTTP status). */
export type ConnectionState = "connecting" | "live" | "reconnecting" | "refused" | "closed";
export interface Connection {
  state: ConnectionState;
  detail: string | null;
}

/** The check the page shows: the model's stored one at first, then the live answers. */
export type ShownCheck = Schemas["CheckResult"] & { elapsed_ms?: number; seq?: number | null };

type Outgoing = Omit<Schemas["DraftMessage"], "seq"> | Omit<Schemas["CodeEditMessage"], "seq">;

/** A frame of the socket as a LiveAnswer: the service builds them from its pydantic models
 * (backend/messages.py); this only checks the `type` they are told apart by. */
export function readAnswer(text: string): Schemas["LiveAnswer"] | null {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return null;
  }
  if (value === null || typeof value !== "object" || !("type" in value)) return null;
  return value.type === "check" || value.type === "error" ? (value as Schemas["LiveAnswer"]) : null;
}

interface Listeners {
  /** The present draft. */
  draft: () => ModelDocument;
  /** Each current answer (to the latest message). */
  onAnswer: (answer: Schemas["LiveAnswer"]) => void;
  onStatus: (connection: Connection) => void;
  /** The seq of each message that went out. */
  onSent?: (seq: number) => void;
  /** An answer to a message that a newer one overtook. */
  onOvertaken?: (answer: Schemas["LiveAnswer"]) => void;
}

export class LiveCheck {
  private readonly url: string;
  private readonly listeners: Listeners;
  private seq = 0;
  private attempt = 0;
  private pending: Schemas["CodeEditMessage"] | null = null;
  private timer: ReturnType<typeof setTimeout> | undefined = undefined;
  private retry: ReturnType<typeof setTimeout> | undefined = undefined;
  private socket: WebSocket | null = null;
  private stopped = false;

  constructor(modelId: number, listeners: Listeners) {
    this.url = socketUrl(`/ws/models/${modelId}/live`);
    this.listeners = listeners;
    this.open("connecting");
  }

  private open(state: ConnectionState): void {
    this.listeners.onStatus({ state, detail: null });
    const socket = new WebSocket(this.url);
    this.socket = socket;
    socket.onopen = () => {
      this.listeners.onStatus({ state: "live", detail: null });
      this.sendDocument();
    };
    socket.onmessage = (event: MessageEvent<string>) => {
      this.attempt = 0; // the service answers: the next drop starts the retries afresh
      const answer = readAnswer(event.data);
      if (!answer) return;
      if (answer.seq === this.seq) this.listeners.onAnswer(answer);
      else this.listeners.onOvertaken?.(answer); // a newer message is on its way: its answer counts
    };
    socket.onclose = (event) => {
      if (this.socket !== socket || this.stopped) return;
      this.socket = null;
      if (event.code >= 4000 && event.code < 5000) {
        this.listeners.onStatus({ state: "refused", detail: event.reason || `closed with ${event.code}` });
        return;
      }
      const wait = RETRY_MS[Math.min(this.attempt, RETRY_MS.length - 1)];
      this.attempt += 1;
      this.listeners.onStatus({ state: "reconnecting", detail: `attempt ${this.attempt}` });
      this.retry = setTimeout(() => {
        this.open("reconnecting");
      }, wait);
    };
  }

  private send(message: Outgoing): void {
    this.seq += 1;
    if (this.socket?.readyState === WebSocket.OPEN) {
      const sent: Schemas["DraftMessage"] | Schemas["CodeEditMessage"] = { ...message, seq: this.seq };
      this.socket.send(JSON.stringify(sent));
      this.listeners.onSent?.(this.seq);
    } // else: the draft goes whole once the connection is back
  }

  /** The whole draft, now (a pending code edit is part of it). */
  sendDocument(): void {
    clearTimeout(this.timer);
    this.pending = null;
    this.send({ document: this.listeners.draft() });
  }

  /** One processor's code, after DEBOUNCE_MS without another edit (another processor's goes first). */
  sendCode(processor: string, code: string): void {
    clearTimeout(this.timer);
    if (this.pending && this.pending.processor !== processor) this.send(this.pending);
    this.pending = { processor, code, seq: null };
    this.timer = setTimeout(() => {
      const edit = this.pending;
      this.pending = null;
      if (edit) this.send(edit);
    }, DEBOUNCE_MS);
  }

  close(): void {
    this.stopped = true;
    clearTimeout(this.timer);
    clearTimeout(this.retry);
    this.socket?.close();
    this.socket = null;
  }
}

/** Why the service refused a message, in the words of the model (`draft`: the one it was about);
 * a place outside the document (a code edit's fields) goes unsaid. */
export function refusal(answer: Schemas["LiveError"], draft: ModelDocument | null): string {
  const [head, ...place] = answer.loc;
  return head === "document" ? refusalInWords(place, answer.error, namesIn(draft)) : answer.error;
}

/**
 * The live check of a model's draft while `enabled`: {client (a ref to the LiveCheck), check
 * (the last current answer), setCheck, connection, error (of a refused message), sent, overtaken}.
 */
export function useLiveCheck(modelId: number, enabled: boolean, draftRef: RefObject<ModelDocument | null>) {
  const client = useRef<LiveCheck | null>(null);
  const [check, setCheck] = useState<ShownCheck | null>(null);
  const [connection, setConnection] = useState<Connection>({ state: "connecting", detail: null });
  const [error, setError] = useState<string | null>(null);
  const [sent, setSent] = useState(0); // the seq of the last message to the checker
  const [overtaken, setOvertaken] = useState(0); // answers left unused: a newer message was sent

  useEffect(() => {
    if (!enabled) return undefined;
    const live = new LiveCheck(modelId, {
      draft: () => draftRef.current ?? {},
      onAnswer: (answer) => {
        if (answer.type === "check") {
          setCheck(answer);
          setError(null);
        } else {
          setCheck((c) => (c ? { ...c, seq: answer.seq } : c));
          setError(refusal(answer, draftRef.current));
        }
      },
      onStatus: setConnection,
      onSent: setSent,
      onOvertaken: () => {
        setOvertaken((n) => n + 1);
      },
    });
    client.current = live;
    return () => {
      live.close();
      client.current = null;
    };
  }, [enabled, modelId, draftRef]);

  return { client, check, setCheck, connection, error, sent, overtaken };
}
