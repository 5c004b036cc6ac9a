// The course map's "try it" box: the smallest end-to-end use of the math module, so a
// visitor can turn a vector before opening any lesson.
import { parseQuat, parseVec3 } from "./math/parse";
import { norm, rotate, toAxisAngle } from "./math/quat";

const form = document.querySelector<HTMLFormElement>("#rotate-form");
const qInput = document.querySelector<HTMLInputElement>("#q-input");
const pInput = document.querySelector<HTMLInputElement>("#p-input");
const result = document.querySelector<HTMLOutputElement>("#rotate-result");
const error = document.querySelector<HTMLElement>("#rotate-error");

const fmt = (v: number) => (Math.abs(v) < 5e-13 ? "0" : Number(v.toFixed(4)).toString());

function update(): void {
  if (!qInput || !pInput || !result || !error) return;
  let message = "";
  qInput.removeAttribute("aria-invalid");
  pInput.removeAttribute("aria-invalid");
  try {
    const q = parseQuat(qInput.value);
    try {
      const p = parseVec3(pInput.value);
      const r = rotate(q, p);
      const { axis, angle } = toAxisAngle(q);
      const unit = Math.abs(norm(q) - 1) < 1e-9 ? "" : ` (|q| = ${fmt(norm(q))}; q p q⁻¹ ignores the scale)`;
      // textContent, never innerHTML: the input is the student's.
      result.textContent =
        `p′ = (${fmt(r.x)}, ${fmt(r.y)}, ${fmt(r.z)}): a turn of ${fmt((angle * 180) / Math.PI)}° ` +
        `about (${fmt(axis.x)}, ${fmt(axis.y)}, ${fmt(axis.z)})${unit}.`;
    } catch (e) {
      pInput.setAttribute("aria-invalid", "true");
      message = `p: ${e instanceof Error ? e.message : String(e)}`;
    }
  } catch (e) {
    qInput.setAttribute("aria-invalid", "true");
    message = `q: ${e instanceof Error ? e.message : String(e)}`;
  }
  // On bad input the last good result stays, and the message says what is wrong.
  error.textContent = message;
}

form?.addEventListener("input", update);
form?.addEventListener("submit", (e) => {
  e.preventDefault();
});
update();
