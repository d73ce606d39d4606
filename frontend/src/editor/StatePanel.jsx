// The selected state: its class, who writes and reads it; a declared one can be changed or deleted.
import { STATE_CLASSES } from "./edits.js";

export default function StatePanel({ name, info, draft, platform, onClass, onActuator, onDelete }) {
  const processors = Array.isArray(draft.processors) ? draft.processors : [];
  const writers = processors.filter((p) => p && Array.isArray(p.writes) && p.writes.includes(name)).map((p) => p.name);
  const readers = processors
    .filter((p) => p && Array.isArray(p.reads) && (p.reads.includes(name) || p.reads.includes(`mates.${name}`)))
    .map((p) => p.name);
  const declared = STATE_CLASSES.includes(info?.cls) && (draft.states || []).some((s) => s?.name === name);
  const actuators = (platform?.actuators || []).map((a) => a.name);
  return (
    <section className="dd-panel" data-testid="state-panel" aria-label={`state ${name}`}>
      <h3>
        {name} <span className={`dd-kind class-${info?.cls}`}>{info?.cls || "state"}</span>
      </h3>
      {declared ? (
        <div className="dd-fields">
          <label>
            Class
            <select aria-label="Class" value={info.cls} onChange={(e) => onClass(e.target.value)}>
              {STATE_CLASSES.map((c) => (
                <option key={c}>{c}</option>
              ))}
            </select>
          </label>
          {info.cls === "target" && (
            <label>
              Actuator
              <select aria-label="Actuator" value={info.actuator || ""} onChange={(e) => onActuator(e.target.value)}>
                <option value="">none</option>
                {actuators.map((a) => (
                  <option key={a}>{a}</option>
                ))}
              </select>
            </label>
          )}
        </div>
      ) : (
        <p className="muted">
          {info?.cls === "unknown" ? "Not declared, and not a sensor or actuator of the platform." : "From the platform."}
        </p>
      )}
      <p>
        <span className="muted">written by</span> {writers.join(", ") || "nobody"}
        <br />
        <span className="muted">read by</span> {readers.join(", ") || "nobody"}
      </p>
      {declared && (
        <button type="button" className="dd-danger" onClick={onDelete}>
          Delete state
        </button>
      )}
    </section>
  );
}
