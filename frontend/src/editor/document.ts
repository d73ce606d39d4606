// The parts of a model document (and of a platform document) that the editor reads. The API
// carries both as JSON objects (`{[key: string]: unknown}`: a document with errors is stored and
// opened too); what a well-formed one holds is `Schemas["ModelDocument"]` and `Schemas["Platform"]`.
// Their parts are read here through small guards instead of being trusted to have that shape.
import type { Schemas } from "../api";

/** A model document as the service sends and takes it (codegen/model/document.py's format). */
export type ModelDocument = Schemas["RevisionPublic"]["document"];
/** A platform document (the service's copy, or the one a model carries inline). */
export type PlatformDocument = Schemas["PlatformPublic"]["document"];
/** A JSON object of a document: a processor, a state, the layout, the parameters. */
export type Mapping = Record<string, unknown>;
/** A JSON object with a string `name`: what the editor can show of a processor or a state. */
export type Named = Mapping & { name: string };

export const isMapping = (value: unknown): value is Mapping =>
  value !== null && typeof value === "object" && !Array.isArray(value);

export const isNamed = (value: unknown): value is Named => isMapping(value) && typeof value.name === "string";

/** `value` if it is a list, else `[]` (a broken document may have anything there). */
export const listOf = (value: unknown): unknown[] => (Array.isArray(value) ? (value as unknown[]) : []);

/** `value` if it is a JSON object, else `{}`. */
export const mappingOf = (value: unknown): Mapping => (isMapping(value) ? value : {});

/** The strings of a list field (reads, writes), each as the user sees it. */
export const entriesOf = (value: unknown): string[] => listOf(value).map(String);

/** A string field of an entry, or undefined. */
export const textOf = (entry: Mapping, field: string): string | undefined => {
  const value = entry[field];
  return typeof value === "string" ? value : undefined;
};

/** The named processors of a document (broken entries left out). */
export const processorsOf = (document: ModelDocument): Named[] => listOf(document.processors).filter(isNamed);

/** The named state declarations of a document. */
export const statesOf = (document: ModelDocument): Named[] => listOf(document.states).filter(isNamed);

/** The document's editor positions, `{}` where a broken document has something else there. */
export const layoutOf = (document: ModelDocument): Mapping => mappingOf(document.layout);

/** The document's parameters, `{}` where a broken document has something else there. */
export const parametersOf = (document: ModelDocument): Mapping => mappingOf(document.parameters);

/** The processor called `name`, or undefined. */
export function findProcessor(document: ModelDocument, name: string): Named | undefined {
  return processorsOf(document).find((p) => p.name === name);
}

/** The declaration of state `name`, or undefined. */
export function findState(document: ModelDocument, name: string): Named | undefined {
  return statesOf(document).find((s) => s.name === name);
}

/** A sensor, actuator or function of a platform: its name, and its unit and type where given. */
export interface PlatformItem {
  name: string;
  unit: string | undefined;
  type: string | undefined;
}

function itemsOf(platform: PlatformDocument | null, field: "sensors" | "actuators" | "functions"): PlatformItem[] {
  return listOf(platform?.[field])
    .filter(isNamed)
    .map((item) => ({ name: item.name, unit: textOf(item, "unit"), type: textOf(item, "type") }));
}

export const sensorsOf = (platform: PlatformDocument | null): PlatformItem[] => itemsOf(platform, "sensors");
export const actuatorsOf = (platform: PlatformDocument | null): PlatformItem[] => itemsOf(platform, "actuators");
export const functionsOf = (platform: PlatformDocument | null): PlatformItem[] => itemsOf(platform, "functions");
