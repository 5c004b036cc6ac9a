// @vitest-environment happy-dom
import { describe, expect, it, vi } from "vitest";
import { parseVec3 } from "../../../src/math/parse";
import type { Vec3 } from "../../../src/math/vec3";
import { field, radioGroup, range, select } from "../../../src/widgets/kit/controls";
import { el } from "../../../src/widgets/kit/dom";

describe("range", () => {
  const make = (onInput = vi.fn()) =>
    range({
      id: "w-angle",
      label: "Angle θ",
      className: "aa-angle",
      outputClass: "aa-angle-out",
      min: -360,
      max: 720,
      step: 1,
      show: (v) => `${v}°`,
      onInput,
    });

  it("is a labelled slider with its output, both classes on each part", () => {
    const r = make();
    expect(r.row.className).toBe("kit-row kit-range aa-angle");
    expect(r.row.querySelector("label")?.htmlFor).toBe("w-angle");
    expect([r.input.type, r.input.min, r.input.max, r.input.step]).toEqual(["range", "-360", "720", "1"]);
    expect(r.output.className).toBe("kit-output aa-angle-out");
    expect(r.output.getAttribute("for")).toBe("w-angle");
  });

  it("shows a value in the slider, its output and its words for a screen reader", () => {
    const r = make();
    r.set(90);
    expect(r.input.value).toBe("90");
    expect(r.output.textContent).toBe("90°");
    expect(r.input.getAttribute("aria-valuetext")).toBe("90°");
  });

  it("hands the slider's number to the widget on input", () => {
    const onInput = vi.fn();
    const r = make(onInput);
    r.input.value = "45";
    r.input.dispatchEvent(new Event("input"));
    expect(onInput).toHaveBeenCalledWith(45);
  });
});

describe("field", () => {
  const make = (commit = vi.fn()) => {
    let current = "0, 0, 1";
    const f = field<Vec3>({
      id: "w-axis",
      label: "Axis x, y, z",
      className: "aa-axis",
      errorClass: "aa-error",
      parse: (text) => {
        const v = parseVec3(text);
        if (v.x === 0 && v.y === 0 && v.z === 0) throw new RangeError("the zero vector has no direction");
        return v;
      },
      commit: (v: Vec3, text: string) => {
        current = text;
        commit(v, text);
      },
      refused: (reason) => `Not an axis: ${reason}. The axis is still ${current}.`,
      fallbackReason: "give three numbers x, y, z",
    });
    document.body.append(f.row);
    return f;
  };

  it("ties the error line to the input for a screen reader, and says it politely", () => {
    const f = make();
    expect(f.input.getAttribute("aria-describedby")).toBe("w-axis-error");
    expect(f.error.id).toBe("w-axis-error");
    expect(f.error.getAttribute("aria-live")).toBe("polite");
    expect(f.error.className).toBe("kit-error aa-error");
  });

  it("commits on Enter with the trimmed text, and on change (leaving the field)", () => {
    const commit = vi.fn();
    const f = make(commit);
    f.input.value = " 1, 0, 0 ";
    f.input.dispatchEvent(new KeyboardEvent("keydown", { key: "Enter" }));
    expect(commit).toHaveBeenLastCalledWith({ x: 1, y: 0, z: 0 }, "1, 0, 0");
    f.input.value = "0,1,0";
    f.input.dispatchEvent(new Event("change"));
    expect(commit).toHaveBeenLastCalledWith({ x: 0, y: 1, z: 0 }, "0,1,0");
    expect(commit).toHaveBeenCalledTimes(2);
  });

  it("refuses a text it cannot read in words, marks it invalid, and commits nothing", () => {
    const commit = vi.fn();
    const f = make(commit);
    f.input.value = "0, 0, 0";
    expect(f.commit()).toBe(false);
    expect(commit).not.toHaveBeenCalled();
    expect(f.error.textContent).toBe(
      "Not an axis: the zero vector has no direction. The axis is still 0, 0, 1.",
    );
    expect(f.input.getAttribute("aria-invalid")).toBe("true");
    // A good text afterwards clears the message.
    f.input.value = "1, 1, 0";
    expect(f.commit()).toBe(true);
    expect(f.error.textContent).toBe("");
    expect(f.input.hasAttribute("aria-invalid")).toBe(false);
  });

  it("does not overwrite what the student is typing", () => {
    const f = make();
    f.show("0, 0, 1");
    expect(f.input.value).toBe("0, 0, 1");
    f.input.focus();
    f.input.value = "1, 2";
    f.show("0, 0, 1");
    expect(f.input.value).toBe("1, 2");
  });
});

describe("field in draft mode (onDraft)", () => {
  const make = () => {
    const commit = vi.fn();
    const onDraft = vi.fn();
    const onRefused = vi.fn();
    const f = field<Vec3>({
      id: "w-v",
      label: "v",
      className: "w-field",
      errorClass: "w-error",
      inputClass: "w-input",
      parse: parseVec3,
      commit,
      onDraft,
      onRefused,
      refused: (reason, { text }) => [`v: ${reason}`, el("span", { className: "w-typed", text })],
      fallbackReason: "not a vector",
    });
    document.body.append(f.row);
    const type = (text: string) => {
      f.input.value = text;
      f.input.dispatchEvent(new Event("input"));
    };
    const enter = () => f.input.dispatchEvent(new KeyboardEvent("keydown", { key: "Enter" }));
    return { f, commit, onDraft, onRefused, type, enter };
  };

  it("hands each keystroke that parses over as a draft, and commits nothing until Enter", () => {
    const { f, commit, onDraft, type, enter } = make();
    type("1");
    expect(onDraft).not.toHaveBeenCalled();
    type("1, 0, 0 ");
    expect(onDraft).toHaveBeenLastCalledWith({ x: 1, y: 0, z: 0 }, "1, 0, 0");
    type("1, 2, 0");
    expect(onDraft).toHaveBeenLastCalledWith({ x: 1, y: 2, z: 0 }, "1, 2, 0");
    expect(onDraft).toHaveBeenCalledTimes(2);
    expect(commit).not.toHaveBeenCalled();
    enter();
    expect(commit).toHaveBeenCalledExactlyOnceWith({ x: 1, y: 2, z: 0 }, "1, 2, 0");
    expect(f.input.className).toBe("w-input");
  });

  it("shows the reason for a keystroke it cannot read, keeps the last draft and commits that one", () => {
    const { f, commit, onDraft, onRefused, type, enter } = make();
    type("0, 1, 0");
    type("0, 1, 0,");
    expect(onDraft).toHaveBeenCalledTimes(1);
    expect(onRefused).toHaveBeenCalledTimes(1);
    expect(f.input.getAttribute("aria-invalid")).toBe("true");
    expect(f.error.textContent).toMatch(/^v: /u);
    // The refusal's nodes, with the typed text as text, never as markup.
    expect(f.error.querySelector(".w-typed")?.textContent).toBe("0, 1, 0,");
    f.input.dispatchEvent(new Event("change"));
    expect(commit).toHaveBeenCalledExactlyOnceWith({ x: 0, y: 1, z: 0 }, "0, 1, 0");
    // The reason stays while the text is still wrong, and the draft is not committed twice.
    expect(f.error.textContent).toMatch(/^v: /u);
    enter();
    expect(commit).toHaveBeenCalledTimes(1);
    type("0, 1, 1");
    expect(f.error.textContent).toBe("");
    expect(f.input.hasAttribute("aria-invalid")).toBe(false);
  });

  it("does not speak its error line at each keystroke: aria-describedby gives it with the field", () => {
    const { f } = make();
    expect(f.error.hasAttribute("aria-live")).toBe(false);
    expect(f.input.getAttribute("aria-describedby")).toBe("w-v-error");
    expect(f.error.className).toBe("kit-error w-error");
  });

  it("a reset shows the state's text in a focused field and drops the draft not yet committed", () => {
    const { f, commit, type, enter } = make();
    f.input.focus();
    type("3, 0, 0");
    type("3, 0, x");
    f.reset("0, 0, 1");
    expect(f.input.value).toBe("0, 0, 1");
    expect(f.error.textContent).toBe("");
    expect(f.input.hasAttribute("aria-invalid")).toBe(false);
    type("0, 0, y");
    enter();
    expect(commit).not.toHaveBeenCalled();
  });
});

describe("radioGroup and select", () => {
  it("a radio group names its radios uniquely and checks the state's value", () => {
    const onChange = vi.fn();
    const g = radioGroup({
      name: "w-frame",
      legend: "Read each product as",
      className: "co-frames",
      choices: [
        { value: "world", label: "world" },
        { value: "body", label: "body" },
      ],
      onChange,
    });
    expect(g.fieldset.querySelector("legend")?.textContent).toBe("Read each product as");
    expect([...g.radios.values()].map((r) => [r.id, r.name])).toEqual([
      ["w-frame-world", "w-frame"],
      ["w-frame-body", "w-frame"],
    ]);
    g.set("body");
    expect(g.radios.get("body")?.checked).toBe(true);
    expect(g.radios.get("world")?.checked).toBe(false);
    const world = g.radios.get("world");
    if (!world) throw new Error("no world radio");
    world.checked = true;
    world.dispatchEvent(new Event("change"));
    expect(onChange).toHaveBeenCalledWith("world");
  });

  it("a select hands over only a value of its own", () => {
    const onChange = vi.fn();
    const s = select({
      id: "w-op",
      label: "Operation",
      className: "qc-op",
      choices: [
        { value: "add", label: "p + q" },
        { value: "mul", label: "pq" },
      ],
      onChange,
    });
    s.set("mul");
    expect(s.select.value).toBe("mul");
    // An option added by hand in the DevTools is not a state the widget can take.
    const forged = document.createElement("option");
    forged.value = "__proto__";
    s.select.append(forged);
    s.select.value = "__proto__";
    s.select.dispatchEvent(new Event("change"));
    expect(onChange).not.toHaveBeenCalled();
    s.select.value = "add";
    s.select.dispatchEvent(new Event("change"));
    expect(onChange).toHaveBeenCalledWith("add");
  });
});
