// The course map's "try it" box: the smallest end-to-end use of the math module, so a
// visitor can turn a vector before opening any lesson.
import { parseQuat, parseVec3 } from "./math/parse";
import type { Quat } from "./math/quat";
import { norm, normSq, rotate, toAxisAngle } from "./math/quat";

const form = document.querySelector<HTMLFormElement>("#rotate-form");
const qInput = document.querySelector<HTMLInputElement>("#q-input");
const pInput = document.querySelector<HTMLInputElement>("#p-input");
const result = document.querySelector<HTMLOutputElement>("#rotate-result");
const error = document.querySelector<HTMLElement>("#rotate-error");

const fmt = (v: number) => (Math.abs(v) < 5e-13 ? "0" : Number(v.toFixed(4)).toString());

/** Each field's own problem, so that a message never blames the other field. */
function read<T>(input: HTMLInputElement, name: string, parse: (text: string) => T): T | string {
  try {
    const value = parse(input.value);
    input.removeAttribute("aria-invalid");
    return value;
  } catch (e) {
    input.setAttribute("aria-invalid", "true");
    return `${name}: ${e instanceof Error ? e.message : String(e)}`;
  }
}

function readRotation(text: string): Quat {
  const q = parseQuat(text);
  if (normSq(q) === 0) throw new RangeError("the zero quaternion has no inverse, so it is no rotation");
  return q;
}

let shown = false;

function update(): void {
  if (!qInput || !pInput || !result || !error) return;
  const q = read(qInput, "q", readRotation);
  const p = read(pInput, "p", parseVec3);
  const problems = [q, p].filter((v): v is string => typeof v === "string");
  if (typeof q !== "string" && typeof p !== "string") {
    const r = rotate(q, p);
    const { axis, angle } = toAxisAngle(q);
    const n = norm(q);
    // Within 1e-9 of 1 it is a unit quaternion as typed (0.7071 is not: it is off by 1e-5).
    const unit = Math.abs(n - 1) < 1e-9 ? "" : ` (|q| = ${n.toPrecision(6)}; q p q⁻¹ ignores the scale)`;
    // textContent, never innerHTML: the input is the student's.
    result.textContent =
      `p′ = (${fmt(r.x)}, ${fmt(r.y)}, ${fmt(r.z)}): a turn of ${fmt((angle * 180) / Math.PI)}° ` +
      `about (${fmt(axis.x)}, ${fmt(axis.y)}, ${fmt(axis.z)})${unit}.`;
    result.classList.remove("is-stale");
    shown = true;
  } else if (shown) {
    // The last good result stays, marked as such, and the message says what is wrong.
    result.classList.add("is-stale");
    problems.push("The result shown is for the last valid input.");
  }
  error.textContent = problems.join(" ");
}

form?.addEventListener("input", update);
form?.addEventListener("submit", (e) => {
  e.preventDefault();
});
update();
