// The node editor of a stored model: the hypergraph of the draft, the selected processor's code,
// live validation of every change, and saving as a new revision. The draft lives here and only
// here changes; nothing but "Load head" (after asking) ever replaces it.
import { useCallback, useEffect, useMemo, useRef, useState } from "react";
import { api } from "../api";
import { DiagnosticTable, ScheduleList } from "../check/Diagnostics";
import { StatusLine } from "./CheckPanel";
import * as edits from "./edits";
import GraphView from "./GraphView";
import { useLiveCheck } from "./live";
import { nameProblem } from "./names";
import ProcessorPanel from "./ProcessorPanel";
import SavePanel from "./SavePanel";
import { useSaving } from "./saving";
import StatePanel from "./StatePanel";
import { guardLeaving } from "../router";
import StructurePanel from "./StructurePanel";
import "./editor.css";

/** The platform a document names (the service's copy), or the inline one it carries. */
async function platformOf(document) {
  if (document.platform && typeof document.platform === "object") return document.platform;
  if (typeof document.platform !== "string") return null;
  return (await api(`/platforms/${encodeURIComponent(document.platform)}`, { keepFloats: true })).document;
}

function stateInfo(draft, platform, name) {
  const declared = (Array.isArray(draft.states) ? draft.states : []).find((s) => s?.name === name);
  if (declared) return { cls: declared.class, actuator: declared.actuator };
  if ((platform?.sensors || []).some((s) => s.name === name)) return { cls: "sensor" };
  if ((platform?.actuators || []).some((a) => a.name === name)) return { cls: "actuator" };
  return { cls: "unknown" };
}

/** Leaving with unsaved changes asks first: closing or reloading the page, or another route of
 * the app (a link, the Back button). */
function useLeaveWarning(dirty) {
  useEffect(() => {
    if (!dirty) return undefined;
    const unload = (event) => {
      event.preventDefault();
      event.returnValue = "";
    };
    window.addEventListener("beforeunload", unload);
    const lift = guardLeaving(() => window.confirm("Leave the editor? Your unsaved changes are lost."));
    return () => {
      window.removeEventListener("beforeunload", unload);
      lift();
    };
  }, [dirty]);
}

export default function Editor({ modelId }) {
  const [model, setModel] = useState(null);
  const [platform, setPlatform] = useState(null);
  const [loadError, setLoadError] = useState(null);
  const [draft, setDraft] = useState(null);
  const draftRef = useRef(null);
  const [selection, setSelection] = useState(null);
  const [codeKey, setCodeKey] = useState(0); // a new one re-creates the code editor: the draft was replaced
  const [allSensors, setAllSensors] = useState(false);
  const [reveal, setReveal] = useState(null); // a diagnostic whose place the code editor shows

  const replaceDraft = useCallback((document) => {
    draftRef.current = document;
    setDraft(document);
    setCodeKey((k) => k + 1);
  }, []);
  const saving = useSaving(modelId, draftRef, replaceDraft);
  const { loaded: savedAs } = saving;
  const { client: live, check, setCheck, connection, error: liveError, sent, overtaken } = useLiveCheck(
    modelId,
    model !== null,
    draftRef,
  );

  useEffect(() => {
    let cancelled = false;
    (async () => {
      try {
        const detail = await api(`/models/${modelId}`, { keepFloats: true });
        let found = null;
        try {
          found = await platformOf(detail.document);
        } catch (e) {
          if (!cancelled) setLoadError(`the platform: ${e.message}`);
        }
        if (cancelled) return;
        setPlatform(found);
        setCheck(detail.check);
        replaceDraft(detail.document);
        savedAs(detail.revision.id, detail.document);
        setModel(detail);
      } catch (e) {
        if (!cancelled) setLoadError(e.message);
      }
    })();
    return () => {
      cancelled = true;
    };
  }, [modelId, replaceDraft, savedAs, setCheck]);

  /** A structural change: the whole draft goes to the checker. */
  const change = useCallback((edit) => {
    const next = edit(draftRef.current);
    if (next === draftRef.current) return;
    draftRef.current = next;
    setDraft(next);
    live.current?.sendDocument();
  }, []);
  const onMoved = useCallback((positions) => {
    const next = edits.setPositions(draftRef.current, positions); // positions need no check
    draftRef.current = next;
    setDraft(next);
  }, []);
  const onCode = useCallback((name, code) => {
    const next = edits.setCode(draftRef.current, name, code);
    draftRef.current = next;
    setDraft(next);
    live.current?.sendCode(name, code);
  }, []);
  /** Rename processor or state `from` (`type`) to `to`: why not, or null once it is done. */
  const onRename = useCallback(
    (type, from, to) => {
      if (to === from) return null;
      const why = nameProblem(to, draftRef.current, platform, { processor: type === "processor" });
      if (why) return why;
      change((d) => (type === "processor" ? edits.renameProcessor : edits.renameState)(d, from, to));
      setSelection({ type, name: to });
      setReveal(null);
      return null;
    },
    [change, platform],
  );
  const onEdit = useCallback(
    (edit) => change((d) => (edit.read ? edits.addRead(d, ...edit.read) : edits.addWrite(d, ...edit.write))),
    [change],
  );
  const onDelete = useCallback(
    ({ nodes, edges }) => {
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

  if (!model) {
    return loadError ? (
      <div className="page error" role="alert">
        Model {modelId}: {loadError}
      </div>
    ) : (
      <div className="page muted">Loading model {modelId}…</div>
    );
  }

  const diagnostics = check?.diagnostics || [];
  const processor = selection?.type === "processor" ? edits.findProcessor(draft, selection.name) : null;
  const state = selection?.type === "state" ? selection.name : null;

  return (
    <div className="dd-editor" data-testid="editor">
      <header className="dd-editor-bar">
        <h2>{model.name}</h2>
        <SavePanel
          dirty={dirty}
          busy={saving.status.busy}
          base={saving.base}
          branch={saving.branch}
          notice={saving.status.notice}
          error={saving.status.error}
          conflict={saving.status.conflict}
          onSave={saving.save}
          onLoadHead={async () => (await saving.loadHead(model.default_branch)) && live.current?.sendDocument()}
        />
        <label className="dd-toggle">
          <input type="checkbox" checked={allSensors} onChange={(e) => setAllSensors(e.target.checked)} /> all sensors
        </label>
      </header>
      <StatusLine
        check={check}
        connection={connection}
        sent={sent}
        overtaken={overtaken}
        error={liveError || loadError}
      />
      <div className="dd-editor-body">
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
        />
        <aside className="dd-side">
          {processor && (
            <ProcessorPanel
              key={processor.name}
              processor={processor}
              codeKey={codeKey}
              diagnostics={diagnostics}
              reveal={reveal}
              onCode={(code) => onCode(processor.name, code)}
              onField={(field, value) => change((d) => edits.setProcessorField(d, processor.name, field, value))}
              onRename={(name) => onRename("processor", processor.name, name)}
              onRemoveLink={(kind, entry) =>
                change((d) => (kind === "read" ? edits.removeRead : edits.removeWrite)(d, processor.name, entry))
              }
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
              onClass={(cls) => change((d) => edits.setStateFields(d, state, { class: cls }))}
              onActuator={(actuator) => change((d) => edits.setStateFields(d, state, { actuator: actuator || undefined }))}
              onFields={(fields) => change((d) => edits.setStateFields(d, state, fields))}
              onRename={(name) => onRename("state", state, name)}
              onDelete={() => {
                change((d) => edits.removeState(d, state));
                setSelection(null);
              }}
            />
          )}
          {!processor && !state && <p className="muted">Select a processor to edit its code, or a state.</p>}
          <section className="dd-panel">
            <h3>Diagnostics</h3>
            <DiagnosticTable
              diagnostics={diagnostics}
              onPick={(d) => {
                if (d.processor) setSelection({ type: "processor", name: d.processor });
                else if (d.state) setSelection({ type: "state", name: d.state });
                setReveal(d.processor && d.line ? { ...d } : null); // a new object: shown again on a second click
              }}
            />
          </section>
          <section className="dd-panel">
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
            onAddState={(name, cls, actuator) => change((d) => edits.addState(d, name, cls, actuator))}
            onSetParameter={(name, value, previous) => change((d) => edits.setParameter(d, name, value, previous))}
            onRemoveParameter={(name) => change((d) => edits.removeParameter(d, name))}
          />
        </aside>
      </div>
    </div>
  );
}
