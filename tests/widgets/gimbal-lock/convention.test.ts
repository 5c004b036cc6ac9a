// @vitest-environment happy-dom
/**
 * <gimbal-lock> follows the page's convention (issue 16): a switch keeps the rotation and
 * reads its angles again in the new order, the rings and every name follow, the lock is the
 * new order's middle angle at ±90°, the link carries the new angles, Reset goes back to the
 * lesson's own orientation, and a widget away from the page stops listening.
 */
import { afterEach, describe, expect, it } from "vitest";
import type { Convention } from "../../../src/math/convention";
import { COURSE, PRESETS } from "../../../src/math/convention";
import type { Quat } from "../../../src/math/quat";
import { sameRotation } from "../../../src/math/quat";
import { orientation } from "../../../src/widgets/gimbal-lock/gimbal";
import "../../../src/widgets/gimbal-lock/index";
import { setActiveConvention } from "../../../src/widgets/kit/convention";
import { place } from "../kit/step-walk";

/** The readout shows four decimals; the angles a switch writes are rounded so, and rebuild q to this. */
const ROUNDED = 1e-5;

afterEach(() => {
  setActiveConvention(COURSE);
  history.replaceState(null, "", location.pathname);
});

function line(w: HTMLElement, name: string): HTMLElement {
  const li = w.querySelector<HTMLElement>(`.gl-state li[data-value="${name}"]`);
  if (!li) throw new Error(`no readout line ${name}`);
  return li;
}

function shownQ(w: HTMLElement): Quat {
  const [w0 = NaN, x = NaN, y = NaN, z = NaN] = (line(w, "q").dataset.exact ?? "").split(",").map(Number);
  return { w: w0, x, y, z };
}

function angle(w: HTMLElement, name: "yaw" | "pitch" | "roll"): number {
  return Number(line(w, name).dataset.exact);
}

function angles(w: HTMLElement): { yaw: number; pitch: number; roll: number } {
  return { yaw: angle(w, "yaw"), pitch: angle(w, "pitch"), roll: angle(w, "roll") };
}

function labels(w: HTMLElement): string[] {
  return [...w.querySelectorAll(".gl-angle-label")].map((l) => l.textContent.trim());
}

function lockButton(w: HTMLElement, index: number): HTMLButtonElement {
  const b = w.querySelectorAll<HTMLButtonElement>(".gl-lock-buttons button")[index];
  if (!b) throw new Error("no lock button");
  return b;
}

async function urlSettled(): Promise<URLSearchParams> {
  // The URL is written on a throttle: wait it out.
  await new Promise((r) => setTimeout(r, 400));
  return new URLSearchParams(location.search);
}

describe("<gimbal-lock> and the convention switch", () => {
  it.each([
    ["three.js's XYZ", PRESETS.three, ["x (outer) about X", "y (middle) about Y", "z (inner) about Z"]],
    ["Unity's", PRESETS.unity, ["y (outer) about Y", "x (middle) about X", "z (inner) about Z"]],
    ["ROS's ZYX", PRESETS.ros, ["z (outer) about Z", "y (middle) about Y", "x (inner) about X"]],
  ] as const)("keeps the rotation and reads it again in %s order, named by it", async (_, c, names) => {
    const w = place("gimbal-lock", { yaw: "30", pitch: "20", roll: "10" });
    const before = shownQ(w);
    expect(labels(w)).toEqual(["Yaw ψ about Y", "Pitch ϑ about X", "Roll φ about Z"]);
    setActiveConvention(c);
    expect(sameRotation(shownQ(w), before, ROUNDED)).toBe(true);
    expect(sameRotation(orientation(angles(w), c), before, ROUNDED)).toBe(true);
    expect(labels(w)).toEqual(names);
    expect(w.querySelector(".gl-ring-label")?.textContent).toBe(names[0].split(" about")[0]);
    // The link carries the new order's angles.
    const url = await urlSettled();
    expect(Number(url.get(`${w.id}.pitch`))).toBe(angle(w, "pitch"));
    w.remove();
  });

  it("locks at the middle angle of the active order, and says which two merge", () => {
    const w = place("gimbal-lock", { yaw: "30", pitch: "20", roll: "10" });
    setActiveConvention(PRESETS.three);
    expect(w.dataset.locked).toBe("false");
    expect(lockButton(w, 0).textContent).toBe("y to +90° (lock)");
    lockButton(w, 0).click();
    expect(angle(w, "pitch")).toBe(90);
    expect(w.dataset.locked).toBe("true");
    expect(line(w, "locked").textContent).toMatch(/^locked: yes: at y \(middle\) \+90°, only x \+ z = /u);
    // Back in the course's order the same rotation has pitch far from ±90°: no lock.
    const q = shownQ(w);
    setActiveConvention(COURSE);
    expect(sameRotation(shownQ(w), q, ROUNDED)).toBe(true);
    expect(Math.abs(angle(w, "pitch"))).toBeLessThan(80);
    expect(w.dataset.locked).toBe("false");
    w.remove();
  });

  it("Reset goes back to the lesson's own orientation, read in the page's order", () => {
    const w = place("gimbal-lock", { yaw: "30", pitch: "20", roll: "10" });
    const lesson = shownQ(w);
    setActiveConvention(PRESETS.unity);
    lockButton(w, 1).click();
    expect(sameRotation(shownQ(w), lesson, 1e-3)).toBe(false);
    w.querySelector<HTMLButtonElement>(".widget-reset")?.click();
    expect(sameRotation(shownQ(w), lesson, ROUNDED)).toBe(true);
    // Unity's axes mirror the course's: its y and x angles are the course's yaw and pitch turned round.
    expect(angles(w)).toEqual({ yaw: -30, pitch: -20, roll: 10 });
    w.remove();
  });

  it("writes the angles so that a link cannot mistake them for the lesson's own", async () => {
    const w = place("gimbal-lock", { yaw: "30", pitch: "20", roll: "10" });
    setActiveConvention(PRESETS.three);
    for (const [name, v] of [
      ["yaw", "30"],
      ["pitch", "20"],
      ["roll", "10"],
    ] as const) {
      const field = w.querySelector<HTMLInputElement>(`[id="${w.id}-${name}-typed"]`);
      if (!field) throw new Error("no typed field");
      field.value = v;
      field.dispatchEvent(new Event("change", { bubbles: true }));
      field.dispatchEvent(new KeyboardEvent("keydown", { key: "Enter", bubbles: true }));
    }
    expect(angles(w)).toEqual({ yaw: 30, pitch: 20, roll: 10 });
    // XYZ's (30°, 20°, 10°) is not the lesson's YXZ (30°, 20°, 10°): one of them is in the link.
    const url = await urlSettled();
    expect(url.get(`${w.id}.pitch`)).toBe("20.0");
    w.remove();
  });

  it("stops listening away from the page, and catches up when it is back", () => {
    const w = place("gimbal-lock", { yaw: "30", pitch: "20", roll: "10" });
    const parent = w.parentElement;
    w.remove();
    const c: Convention = PRESETS.ros;
    setActiveConvention(c);
    expect(labels(w)[0]).toBe("Yaw ψ about Y");
    parent?.append(w);
    expect(labels(w)[0]).toBe("z (outer) about Z");
    w.remove();
  });
});
