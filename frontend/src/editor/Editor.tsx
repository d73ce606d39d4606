// The node editor of a stored model: the hypergraph of the draft, the selected processor's code,
// live validation of every change, and saving as a new revision. The draft lives here and only
// here changes, each change through `change`, one step of the undo history (draft.ts); nothing but
// undo, redo and "Load head" (after asking) puts another document in its place.
import { useCallback, useEffect, useMemo, useRef, useState } from "react";
import { client, okKeepingFloats, type Schemas } from "../api";
import { DiagnosticTable, ScheduleList } from "../check/Diagnostics";
import { useLeaveGuard } from "../routes";
import { StatusLine } from "./CheckPanel";
import * as clipboard from "./clipboard";
import {
  actuatorsOf,
  findProcessor,
  findState,
  isMapping,
  sensorsOf,
  type ModelDocument,
  type PlatformDocument,
} from "./document";
import { useDraft } from "./draft";
import * as edits from "./edits";
import type { EditorEdge, EditorNode, ConnectionEdit } from "./graph";
import GraphView, { type GraphControl, type Selection } from "./GraphView";
import { useCommandKeys, type Command } from "./keys";
import { useLiveCheck } from "./live";
import { nameProblem } from "./names";
import ProcessorPanel from "./ProcessorPanel";
import SavePanel from "./SavePanel";
import { useSaving } from "./saving";
import StatePanel, { type StateInfo } from "./StatePanel";
import StructurePanel from "./StructurePanel";
import { diagnosticInWords } from "./wording";
import styles from "./Editor.module.css";
import side from "./SidePanel.module.css";

const LEAVE_QUESTION = "Leave the editor? Your unsaved changes are lost.";

/** The platform a document names (the service's copy), or the inline one it carries. */
async function platformOf(document: ModelDocument, signal: AbortSignal): Promise<PlatformDocument | null> {
  if (isMapping(document.platform)) return document.platform;
  if (typeof document.platform !== "string") return null;
  const platform = await okKeepingFloats<Schemas["PlatformPublic"]>(
    client.GET("/api/platforms/{name}", { params: { path: { name: document.platform } }, parseAs: "text", signal }),
  );
  return platform.document;
}

function stateInfo(draft: ModelDocument, platform: PlatformDocument | null, name: string): StateInfo {
  const declared = findState(draft, name);
  if (declared) return { cls: String(declared.class) };
  if (sensorsOf(platform).some((s) => s.name === name)) return { cls: "sensor" };
  if (actuatorsOf(platform).some((a) => a.name === name)) return { cls: "actuator" };
  return { cls: "unknown" };
}

/** Leaving with unsaved changes asks first: closing or reloading the page (the browser asks), or
 * another route of the app (a link, the Back button: useLeaveGuard). */
function useLeaveWarning(dirty: boolean) {
  useLeaveGuard(dirty, LEAVE_QUESTION);
  useEffect(() => {
    if (!dirty) return undefined;
    const unload = (event: BeforeUnloadEvent) => {
      event.preventDefault();
    };
    window.addEventListener("beforeunload", unload);
    return () => {
      window.removeEventListener("beforeunload", unload);
    };
  }, [dirty]);
}

const message = (e: unknown) => (e instanceof Error ? e.message : String(e));

/** How a change reaches the checker: the whole draft, nothing (moves; code goes as typed), and
 * the history group it joins (one step for a run of typing). */
interface ChangeOptions {
  check?: "document" | "none";
  group?: string;
}

/** The processors and declared states among the nodes selected in the graph. */
function pickedOf(nodes: EditorNode[], draft: ModelDocument): clipboard.Picked {
  return {
    processors: nodes.flatMap((n) => (n.type === "processor" ? [n.data.name] : [])),
    states: nodes.flatMap((n) => (n.type === "state" && findState(draft, n.data.name) ? [n.data.name] : [])),
  };
}

function UndoButtons({ undo, redo }: { undo: (() => void) | null; redo: (() => void) | null }) {
  return (
    <span className={styles.history}>
      <button type="button" title="Undo the last change of the draft (Ctrl+Z)" disabled={!undo} onClick={undo ?? undefined}>
        ↶ Undo
      </button>
      <button
        type="button"
        title="Redo the change undone last (Ctrl+Shift+Z or Ctrl+Y)"
        disabled={!redo}
        onClick={redo ?? undefined}
      >
        ↷ Redo
      </button>
    </span>
  );
}

export default function Editor({ modelId }: { modelId: number }) {
  const [model, setModel] = useState<Schemas["ModelDetail"] | null>(null);
  const [platform, setPlatform] = useState<PlatformDocument | null>(null);
  const [loadError, setLoadError] = useState<string | null>(null);
  const { draft, draftRef, codeKey, set: setDraft, load: loadDraft, replace: replaceDraft, ...history } = useDraft();
  const [selection, setSelection] = useState<Selection | null>(null);
  const graph = useRef<GraphControl>(null);
  const [editNotice, setEditNotice] = useState<string | null>(null); // what copy, cut or paste did
  const [saveMessage, setSaveMessage] = useState("");
  const messageField = useRef<HTMLInputElement>(null);
  const [allSensors, setAllSensors] = useState(false);
  const [reveal, setReveal] = useState<Schemas["Diagnostic"] | null>(null); // whose place the code editor shows

  const saving = useSaving(modelId, draftRef, replaceDraft);
  const { loaded: savedAs } = saving;
  const { client: liveRef, check, setCheck, connection, error: liveError, sent, overtaken } = useLiveCheck(
    modelId,
    model !== null,
    draftRef,
  );

  useEffect(() => {
    const request = new AbortController();
    void (async () => {
      try {
        const detail = await okKeepingFloats<Schemas["ModelDetail"]>(
          client.GET("/api/models/{model_id}", {
            params: { path: { model_id: modelId } },
            parseAs: "text",
            signal: request.signal,
          }),
        );
        let found: PlatformDocument | null = null;
        try {
          found = await platformOf(detail.document, request.signal);
        } catch (e) {
          if (!request.signal.aborted) setLoadError(`the platform: ${message(e)}`);
        }
        if (request.signal.aborted) return;
        setPlatform(found);
        setCheck(detail.check);
        loadDraft(detail.document);
        savedAs(detail.revision.id, detail.document);
        setModel(detail);
      } catch (e) {
        if (!request.signal.aborted) setLoadError(message(e));
      }
    })();
    return () => {
      request.abort();
    };
  }, [modelId, loadDraft, savedAs, setCheck]);

  /** Every change of the draft: one step of the undo history; the whole draft goes to the checker
   * unless `check` says otherwise. */
  const change = useCallback(
    (edit: (draft: ModelDocument) => ModelDocument, { check: checking = "document", group }: ChangeOptions = {}) => {
      if (setDraft(edit, group) && checking === "document") liveRef.current?.sendDocument();
    },
    [setDraft, liveRef],
  );
  const onMoved = useCallback(
    (positions: Record<string, edits.Point>) => {
      change((d) => edits.setPositions(d, positions), { check: "none" }); // positions need no check
    },
    [change],
  );
  const onCode = useCallback(
    (name: string, code: string) => {
      change((d) => edits.setCode(d, name, code), { check: "none", group: `code:${name}` });
      liveRef.current?.sendCode(name, code);
    },
    [change, liveRef],
  );
  /** Undo or redo one step: the draft the history gives goes to the checker whole. */
  const undo = () => {
    if (history.undo()) liveRef.current?.sendDocument();
  };
  const redo = () => {
    if (history.redo()) liveRef.current?.sendDocument();
  };

  /** The selection's processors and declared states, or null when none is selected. */
  const picked = (): clipboard.Picked | null => {
    const nodes = graph.current?.selected() ?? [];
    const found = draftRef.current ? pickedOf(nodes, draftRef.current) : null;
    return found && (found.processors.length || found.states.length) ? found : null;
  };
  /** `fragment` pasted into the draft in the visible area, the pasted nodes selected. */
  const pasteFragment = (fragment: clipboard.Fragment) => {
    const into = draftRef.current;
    if (into === null) return;
    const check = (name: string, processor: boolean) => nameProblem(name, into, platform, { processor });
    const at = graph.current?.visibleCentre() ?? [0, 0];
    const pasted = clipboard.paste(into, fragment, check, at);
    change(() => pasted.draft);
    graph.current?.selectNext(pasted.names);
    setEditNotice(`pasted ${pasted.names.join(", ")}`);
  };
  const copy = async (what: clipboard.Picked, verb: string) => {
    if (draftRef.current === null) return;
    const fragment = clipboard.fragmentOf(draftRef.current, what);
    try {
      await navigator.clipboard.writeText(clipboard.fragmentText(fragment, model?.name ?? "a model"));
      setEditNotice(`${verb} ${[...fragment.processors, ...fragment.states].map((n) => n.name).join(", ")}`);
    } catch (e) {
      setEditNotice(`not ${verb}: the clipboard cannot be written (${message(e)})`);
    }
  };
  const pasteClipboard = async () => {
    let text: string;
    try {
      text = await navigator.clipboard.readText();
    } catch (e) {
      setEditNotice(`nothing pasted: the clipboard cannot be read (${message(e)})`);
      return;
    }
    const fragment = clipboard.readFragment(text);
    if (fragment) pasteFragment(fragment);
    else setEditNotice("nothing pasted: the clipboard holds no processors or states of the model format");
  };
  /** Ctrl+S: saves with the message given; without one, the message field is asked for it first. */
  const saveByKey = async () => {
    if (!saveMessage.trim() && document.activeElement !== messageField.current) {
      messageField.current?.focus();
      return;
    }
    if (await saving.save(saveMessage)) setSaveMessage("");
  };
  /** A keyboard command; false leaves the key to the browser (Ctrl+C with nothing selected copies text). */
  const runCommand = (command: Command): boolean => {
    switch (command) {
      case "undo":
        undo();
        return true;
      case "redo":
        redo();
        return true;
      case "save":
        void saveByKey();
        return true;
      case "selectAll":
        graph.current?.selectAll();
        return true;
      case "paste":
        void pasteClipboard();
        return true;
      case "copy":
      case "cut":
      case "duplicate": {
        const selected = picked();
        if (!selected) return false;
        if (command === "copy") void copy(selected, "copied");
        if (command === "cut") {
          void copy(selected, "cut");
          change((d) => clipboard.withoutFragment(d, selected));
          setSelection(null);
        }
        if (command === "duplicate" && draftRef.current) pasteFragment(clipboard.fragmentOf(draftRef.current, selected));
        return true;
      }
      default:
        return false;
    }
  };
  useCommandKeys(runCommand);
  /** Rename processor or state `from` (`type`) to `to`: why not, or null once it is done. */
  const onRename = useCallback(
    (type: Selection["type"], from: string, to: string): string | null => {
      if (to === from || draftRef.current === null) return null;
      const why = nameProblem(to, draftRef.current, platform, { processor: type === "processor" });
      if (why) return why;
      change((d) => (type === "processor" ? edits.renameProcessor : edits.renameState)(d, from, to));
      setSelection({ type, name: to });
      setReveal(null);
      return null;
    },
    [change, draftRef, platform],
  );
  const onEdit = useCallback(
    (edit: ConnectionEdit) => {
      change((d) => ("read" in edit ? edits.addRead(d, ...edit.read) : edits.addWrite(d, ...edit.write)));
    },
    [change],
  );
  const onDelete = useCallback(
    ({ nodes, edges }: { nodes: EditorNode[]; edges: EditorEdge[] }) => {
      change((d) => {
        let next = d;
        for (const e of edges) {
          if (e.data?.kind === "read") next = edits.removeRead(next, e.data.processor, e.data.entry);
          if (e.data?.kind === "write") next = edits.removeWrite(next, e.data.processor, e.data.entry);
        }
        for (const n of nodes) {
          next = n.type === "processor" ? edits.removeProcessor(next, n.data.name) : edits.removeState(next, n.data.name);
        }
        return next;
      });
      if (nodes.length) setSelection(null);
    },
    [change],
  );

  const draftText = useMemo(() => (draft ? JSON.stringify(draft) : null), [draft]);
  const dirty = draftText !== null && draftText !== saving.savedText;
  useLeaveWarning(dirty);

  if (!model || !draft) {
    return loadError ? (
      <div className={`${styles.page} error`} role="alert">
        Model {modelId}: {loadError}
      </div>
    ) : (
      <div className={`${styles.page} muted`}>Loading model {modelId}…</div>
    );
  }

  const diagnostics = (check?.diagnostics ?? []).map(diagnosticInWords);
  const processor = selection?.type === "processor" ? findProcessor(draft, selection.name) : undefined;
  const state = selection?.type === "state" ? selection.name : null;

  return (
    <div className={styles.editor} data-testid="editor">
      <header className={styles.bar}>
        <h2>{model.name}</h2>
        <UndoButtons undo={history.canUndo ? undo : null} redo={history.canRedo ? redo : null} />
        {editNotice && (
          <span className="muted" data-testid="edit-notice" aria-live="polite">
            {editNotice}
          </span>
        )}
        <SavePanel
          dirty={dirty}
          busy={saving.status.busy}
          base={saving.base}
          branch={saving.branch}
          notice={saving.status.notice}
          error={saving.status.error}
          conflict={saving.status.conflict}
          message={saveMessage}
          onMessage={setSaveMessage}
          messageField={messageField}
          onSave={saving.save}
          onLoadHead={async () => {
            if (await saving.loadHead(model.default_branch)) liveRef.current?.sendDocument();
          }}
        />
        <label className={styles.toggle}>
          <input
            type="checkbox"
            checked={allSensors}
            onChange={(e) => {
              setAllSensors(e.target.checked);
            }}
          />{" "}
          all sensors
        </label>
      </header>
      <StatusLine
        check={check}
        connection={connection}
        sent={sent}
        overtaken={overtaken}
        refused={(saving.status.refused?.draft === draft ? saving.status.refused.why : null) ?? liveError}
        dirty={dirty}
        error={loadError}
      />
      <div className={styles.body}>
        <GraphView
          draft={draft}
          platform={platform}
          check={check}
          allSensors={allSensors}
          selection={selection}
          onSelect={setSelection}
          onEdit={onEdit}
          onDelete={onDelete}
          onMoved={onMoved}
          ref={graph}
        />
        <aside className={side.side}>
          {processor && (
            <ProcessorPanel
              key={processor.name}
              processor={processor}
              codeKey={codeKey}
              diagnostics={diagnostics}
              reveal={reveal}
              onCode={(code) => {
                onCode(processor.name, code);
              }}
              onField={(field, value) => {
                change((d) => edits.setProcessorField(d, processor.name, field, value));
              }}
              onRename={(name) => onRename("processor", processor.name, name)}
              onRemoveLink={(kind, entry) => {
                change((d) => (kind === "read" ? edits.removeRead : edits.removeWrite)(d, processor.name, entry));
              }}
              onDelete={() => {
                change((d) => edits.removeProcessor(d, processor.name));
                setSelection(null);
              }}
            />
          )}
          {state && (
            <StatePanel
              key={state}
              name={state}
              info={stateInfo(draft, platform, state)}
              draft={draft}
              platform={platform}
              codeKey={codeKey}
              onClass={(cls) => {
                change((d) => edits.setStateFields(d, state, { class: cls }));
              }}
              onActuator={(actuator) => {
                change((d) => edits.setStateFields(d, state, { actuator: actuator || undefined }));
              }}
              onFields={(fields) => {
                change((d) => edits.setStateFields(d, state, fields));
              }}
              onRename={(name) => onRename("state", state, name)}
              onDelete={() => {
                change((d) => edits.removeState(d, state));
                setSelection(null);
              }}
            />
          )}
          {!processor && !state && <p className="muted">Select a processor to edit its code, or a state.</p>}
          <section className={side.panel}>
            <h3>Diagnostics</h3>
            <DiagnosticTable
              diagnostics={diagnostics}
              onPick={(d: Schemas["Diagnostic"]) => {
                if (d.processor) setSelection({ type: "processor", name: d.processor });
                else if (d.state) setSelection({ type: "state", name: d.state });
                setReveal(d.processor && d.line ? { ...d } : null); // a new object: shown again on a second click
              }}
            />
          </section>
          <section className={side.panel}>
            <h3>Schedule</h3>
            <ScheduleList
              schedule={check?.schedule}
              onPick={setSelection}
              empty="No schedule (the model has errors, or it is not checked yet)."
            />
          </section>
          <StructurePanel
            draft={draft}
            platform={platform}
            onAddProcessor={(name, kind) => {
              change((d) => edits.addProcessor(d, name, kind));
              setSelection({ type: "processor", name });
            }}
            onAddState={(name, cls, actuator) => {
              change((d) => edits.addState(d, name, cls, actuator));
            }}
            onSetParameter={(name, value, previous) => {
              change((d) => edits.setParameter(d, name, value, previous));
            }}
            onRemoveParameter={(name) => {
              change((d) => edits.removeParameter(d, name));
            }}
          />
        </aside>
      </div>
    </div>
  );
}
