// The live validation client of /ws/models/{id}/live (docs/jobs-and-monitoring.md): the whole
// draft after a structural change, one processor's code while typing (debounced), each with a
// `seq`; only the answer to the latest message counts. A dropped connection is opened again and
// gets the whole draft first, since the server's draft of a new connection is the head revision.
import { useEffect, useRef, useState } from "react";
import { socketUrl } from "../api";

const DEBOUNCE_MS = 150;
const RETRY_MS = [250, 500, 1000, 2000, 4000];

export class LiveCheck {
  /**
   * `draft()` gives the present draft; `onAnswer(answer)` gets each current check answer (or
   * error frame); `onStatus({state, detail})` hears "connecting", "live", "reconnecting",
   * "refused" (the server said no: close code 4000 + HTTP status) and "closed"; `onSent(seq)`
   * hears of each message sent.
   */
  constructor(modelId, { draft, onAnswer, onStatus, onSent = () => {}, onOvertaken = () => {} }) {
    this.url = socketUrl(`/ws/models/${modelId}/live`);
    this.draft = draft;
    this.onAnswer = onAnswer;
    this.onStatus = onStatus;
    this.onSent = onSent; // (seq) of each message that went out
    this.onOvertaken = onOvertaken; // (answer) to a message that a newer one overtook
    this.seq = 0;
    this.attempt = 0;
    this.pending = null;
    this.timer = null;
    this.retry = null;
    this.socket = null;
    this.stopped = false;
    this.open("connecting");
  }

  open(state) {
    this.onStatus({ state, detail: null });
    const socket = new WebSocket(this.url);
    this.socket = socket;
    socket.onopen = () => {
      this.onStatus({ state: "live", detail: null });
      this.sendDocument();
    };
    socket.onmessage = (event) => {
      this.attempt = 0; // the service answers: the next drop starts the retries afresh
      let answer;
      try {
        answer = JSON.parse(event.data);
      } catch {
        return;
      }
      if (answer.seq === this.seq) this.onAnswer(answer);
      else this.onOvertaken(answer); // a newer message is on its way: its answer counts
    };
    socket.onclose = (event) => {
      if (this.socket !== socket || this.stopped) return;
      this.socket = null;
      if (event.code >= 4000 && event.code < 5000) {
        this.onStatus({ state: "refused", detail: event.reason || `closed with ${event.code}` });
        return;
      }
      const wait = RETRY_MS[Math.min(this.attempt, RETRY_MS.length - 1)];
      this.attempt += 1;
      this.onStatus({ state: "reconnecting", detail: `attempt ${this.attempt}` });
      this.retry = setTimeout(() => this.open("reconnecting"), wait);
    };
  }

  send(message) {
    this.seq += 1;
    if (this.socket && this.socket.readyState === WebSocket.OPEN) {
      this.socket.send(JSON.stringify({ ...message, seq: this.seq }));
      this.onSent(this.seq);
    } // else: the draft goes whole once the connection is back
  }

  /** The whole draft, now (a pending code edit is part of it). */
  sendDocument() {
    clearTimeout(this.timer);
    this.pending = null;
    this.send({ document: this.draft() });
  }

  /** One processor's code, after DEBOUNCE_MS without another edit (another processor's goes first). */
  sendCode(processor, code) {
    clearTimeout(this.timer);
    if (this.pending && this.pending.processor !== processor) this.send(this.pending);
    this.pending = { processor, code };
    this.timer = setTimeout(() => {
      const edit = this.pending;
      this.pending = null;
      if (edit) this.send(edit);
    }, DEBOUNCE_MS);
  }

  close() {
    this.stopped = true;
    clearTimeout(this.timer);
    clearTimeout(this.retry);
    if (this.socket) this.socket.close();
    this.socket = null;
  }
}

/**
 * The live check of a model's draft while `enabled`: {client (a ref to the LiveCheck), check
 * (the last current answer), setCheck, connection, error (of a refused message), sent, overtaken}.
 */
export function useLiveCheck(modelId, enabled, draftRef) {
  const client = useRef(null);
  const [check, setCheck] = useState(null);
  const [connection, setConnection] = useState({ state: "connecting", detail: null });
  const [error, setError] = useState(null);
  const [sent, setSent] = useState(0); // the seq of the last message to the checker
  const [overtaken, setOvertaken] = useState(0); // answers left unused: a newer message was sent

  useEffect(() => {
    if (!enabled) return undefined;
    const live = new LiveCheck(modelId, {
      draft: () => draftRef.current,
      onAnswer: (answer) => {
        if (answer.type === "check") {
          setCheck(answer);
          setError(null);
        } else {
          setCheck((c) => (c ? { ...c, seq: answer.seq } : c));
          const where = (answer.loc || []).join(".");
          setError(`the service refused the draft${where ? ` at ${where}` : ""}: ${answer.error}`);
        }
      },
      onStatus: setConnection,
      onSent: setSent,
      onOvertaken: () => setOvertaken((n) => n + 1),
    });
    client.current = live;
    return () => {
      live.close();
      client.current = null;
    };
  }, [enabled, modelId, draftRef]);

  return { client, check, setCheck, connection, error, sent, overtaken };
}
