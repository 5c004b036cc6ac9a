/**
 * <exercise-interp kind="…">: the checked exercises of lessons 5 to 8 (problems.ts). The
 * student types a quaternion (or, for gimbal, answers locked yes/no and types an angle);
 * Check says whether it is right and, when it is a common mistake, which one (checker.ts,
 * feedback.ts). Hints come one at a time, the last being the worked solution. "New
 * numbers" draws a seeded variant, kept in the URL as `variant`, and the answers go in the
 * URL once the student leaves a field or checks. Each check goes to the progress store,
 * best score kept.
 *
 * The quaternion kinds follow the toolbar's convention (problems.ts, problemIn): a, b and the
 * quaternions are written in its axes and component order, the answers read in them and kept
 * in the course's. The gimbal keeps the course's yaw, pitch and roll and says so under any
 * other Euler order.
 */
import "../exercise.css";
import "./exercise-interp.css";
import type { AttrSpec, AttrValue } from "../../core/schema";
import type { Convention } from "../../math/convention";
import { sameConvention } from "../../math/convention";
import type { Space } from "../kit/convention";
import { activeConvention, attrTextIn, parseQuatIn } from "../kit/convention";
import { orderWords } from "../kit/format";
import type { Quat } from "../../math/quat";
import { normalize, quat } from "../../math/quat";
import { defineWidget } from "../base";
import type { AnswerField } from "../exercise-kit";
import { texStep } from "../exercise-hints";
import { ExerciseElement, messageClass } from "../exercise-kit";
import { exerciseInterpPurpose, summarizeExerciseInterp } from "../kit/summaries/exercise-interp";
import { el } from "../kit/dom";
import { WIDGETS } from "../../core/schema";
import type { GimbalAnswers, Result, Verdict } from "./checker";
import { checkGimbal, checkQuatAnswers, readDegrees } from "./checker";
import { fieldLabels, hints, message, question, showT } from "./feedback";
import type { Kind, Problem } from "./problems";
import {
  KINDS,
  MAX_VARIANT,
  averageAnswer,
  nextSeed,
  problemFor,
  problemIn,
  shortestArcAnswer,
  unitPair,
} from "./problems";
import type { CodeRotation } from "../kit/code";
import { fromEuler } from "../../math/euler";

const ATTRS = WIDGETS["exercise-interp"].attributes;
/** The answers' attribute value that means "nothing typed". */
const NO_ANSWER = ATTRS.a1.default;
const NONE = quat(0, 0, 0, 0);
const NO_DEG = ATTRS.deg.default;
const UNANSWERED = "unanswered";
const P = "ei";

interface Field extends AnswerField {
  readonly attr: "a1" | "a2" | "deg";
  /** The placeholder as written, "(w, x, y, z)" standing for the active order. */
  readonly placeholder: string;
}

/** Said under the gimbal's question when the toolbar's Euler order is not the course's. */
const GIMBAL_ORDER_NOTE =
  "These are the course's yaw, pitch and roll (intrinsic Y, then X, then Z), whatever Euler order the toolbar is set to.";

interface Choice {
  readonly attr: "locked" | "combination";
  readonly group: HTMLFieldSetElement;
  readonly radios: HTMLInputElement[];
  readonly message: HTMLParagraphElement;
}

class ExerciseInterp extends ExerciseElement<"exercise-interp"> {
  private readonly fieldsBox = el("div", { className: "ei-fields" });
  private fields: Field[] = [];
  private choices: Choice[] = [];
  private readonly hintList = this.hintsFor({
    solutionLabel: "Show the solution",
    steps: () => hints(this.posed),
    item: texStep,
  });
  private shownKey: string | undefined;
  /** The convention the problem is shown in; a switch poses it again. */
  private shownConvention: Convention = activeConvention();
  private builtKind: Kind | undefined;
  /** The problem in the course's convention, as drawn. */
  private problem: Problem = problemFor("shortest-arc", 0);
  /** The problem as the convention shown poses it: what the question, the checker and the hints use. */
  private posed: Problem = this.problem;

  constructor() {
    super("exercise-interp", P);
  }

  private get kind(): Kind {
    return this.kindOf(this.state.kind, KINDS, "shortest-arc");
  }

  /** 0 is the lesson's case. */
  private get seed(): number {
    return this.seedBelow(this.state.variant, MAX_VARIANT);
  }

  /** a1 and a2 are rotations, written in the convention; the gimbal has none. */
  protected override attrSpace(
    values: Readonly<Record<string, AttrValue>>,
    name: string,
    spec: AttrSpec,
  ): Space {
    if ((name === "a1" || name === "a2") && values.kind === "gimbal") return "none";
    return super.attrSpace(values, name, spec);
  }

  /**
   * A switch of convention: each typed quaternion that parses in the convention it was typed
   * in is written again in the new one, the same rotation; a text that does not parse stays.
   */
  protected override conventionChanged(): void {
    const c = activeConvention();
    for (const f of this.fields) {
      const text = f.input.value.trim();
      if (f.attr === "deg" || text === "") continue;
      try {
        const q = parseQuatIn(text, this.shownConvention);
        f.input.value = attrTextIn(q, "full", c) ?? text;
      } catch {
        // Unreadable in either convention: left for Check to say so.
      }
    }
  }

  protected setup(): void {
    this.layout({
      fields: [this.fieldsBox],
      hints: this.hintList,
      another: "New numbers",
      onAnother: () => {
        this.setValues(
          {
            variant: nextSeed(this.seed),
            a1: NONE,
            a2: NONE,
            locked: UNANSWERED,
            combination: UNANSWERED,
            deg: 0,
          },
          { a1: NO_ANSWER, a2: NO_ANSWER, deg: NO_DEG },
        );
      },
      summary: true,
    });
  }

  /* ---------------------------------------------------------------- the form */

  private buildForm(kind: Kind): void {
    this.builtKind = kind;
    this.fields = [];
    this.choices = [];
    this.fieldsBox.replaceChildren();
    if (kind === "gimbal") {
      this.fieldsBox.append(
        this.choice("locked", "Is it locked?", [
          ["yes", "Yes, locked"],
          ["no", "No, not locked"],
        ]),
        this.choice("combination", "Which combination of yaw and roll still matters?", [
          ["difference", "yaw − roll"],
          ["sum", "yaw + roll"],
        ]),
        this.field("deg", "degrees"),
      );
    } else {
      this.fieldsBox.append(this.field("a1", "(w, x, y, z), or w + xi + yj + zk"));
      if (kind === "short-way") this.fieldsBox.append(this.field("a2", "(w, x, y, z)"));
    }
  }

  private choice(attr: Choice["attr"], legendText: string, options: [string, string][]): HTMLFieldSetElement {
    const msg = el("p", { className: messageClass(P, "none"), id: `${this.widgetId}-${attr}-message` });
    const group = el(
      "fieldset",
      { className: "ei-choice", attrs: { "aria-describedby": msg.id } },
      el("legend", { text: legendText }),
    );
    const radios: HTMLInputElement[] = [];
    for (const [value, text] of options) {
      const radio = el("input");
      radio.type = "radio";
      radio.name = `${this.widgetId}-${attr}`;
      radio.value = value;
      radio.addEventListener("change", () => {
        this.clearVerdicts();
        this.syncGimbal();
        this.setValues({ [attr]: value });
      });
      radios.push(radio);
      group.append(el("label", {}, radio, ` ${text}`));
    }
    group.append(msg);
    this.choices.push({ attr, group, radios, message: msg });
    return group;
  }

  private field(attr: Field["attr"], placeholder: string): HTMLDivElement {
    const f: Field = {
      ...this.answerField(attr, () => {
        this.storeAnswers();
      }),
      attr,
      placeholder,
    };
    f.input.placeholder = placeholder.replace("(w, x, y, z)", orderWords());
    // No inputmode="decimal" for the angle: iOS's decimal pad has no minus sign, and the
    // angles asked for go negative (yaw − roll); a Spanish one offers only ",", which
    // parse.ts reads as a decimal comma anyway. The stylesheet lays the field out as a sentence.
    if (attr === "deg") f.wrap.classList.add("ei-angle");
    this.fields.push(f);
    return f.wrap;
  }

  private labelFields(): void {
    const labels = fieldLabels(this.kind, this.lockedAnswer());
    for (const f of this.fields) {
      let text = labels[f.attr] ?? f.attr;
      if (this.posed.kind === "short-way" && f.attr === "a2") text = `${text} ${showT(this.posed.t)} =`;
      f.label.textContent = text;
    }
  }

  /** The combination question is only asked once "locked" is the answer. */
  private syncGimbal(): void {
    const combination = this.choices.find((c) => c.attr === "combination");
    if (combination) combination.group.hidden = this.lockedAnswer() !== "yes";
    this.labelFields();
  }

  private lockedAnswer(): GimbalAnswers["locked"] {
    const v = this.choices.find((c) => c.attr === "locked")?.radios.find((r) => r.checked)?.value;
    return v === "yes" || v === "no" ? v : "";
  }

  private combinationAnswer(): GimbalAnswers["combination"] {
    const v = this.choices.find((c) => c.attr === "combination")?.radios.find((r) => r.checked)?.value;
    return v === "difference" || v === "sum" ? v : "";
  }

  private clearVerdicts(): void {
    for (const f of this.fields) this.clearVerdict(f);
    for (const c of this.choices) {
      c.message.textContent = "";
      c.message.className = messageClass(P, "none");
    }
    this.scoreText.textContent = "";
  }

  /** The answers that parse go in the URL (a typo stays on screen, never in a link). */
  private storeAnswers(): void {
    const values: Record<string, Quat | number> = {};
    const texts: Record<string, string> = {};
    for (const f of this.fields) {
      const text = f.input.value.trim();
      if (text === "") {
        values[f.attr] = f.attr === "deg" ? 0 : NONE;
        texts[f.attr] = f.attr === "deg" ? NO_DEG : NO_ANSWER;
        continue;
      }
      try {
        if (f.attr === "deg") {
          const read = readDegrees(text);
          if ("verdict" in read || Math.abs(read.value) > ATTRS.deg.max) continue;
          values.deg = read.value;
          texts.deg = String(read.value);
        } else {
          values[f.attr] = parseQuatIn(text, this.shownConvention);
          texts[f.attr] = text;
        }
      } catch {
        // Said under the field when it is checked; the URL keeps the last answer that parsed.
      }
    }
    if (Object.keys(values).length > 0) this.setValues(values, texts);
  }

  /* ---------------------------------------------------------------- checking */

  private result(): Result {
    const text = (attr: string): string => this.fields.find((f) => f.attr === attr)?.input.value ?? "";
    if (this.posed.kind === "gimbal") {
      return checkGimbal(this.posed, {
        locked: this.lockedAnswer(),
        combination: this.combinationAnswer(),
        value: text("deg"),
      });
    }
    return checkQuatAnswers(this.posed, { a1: text("a1"), a2: text("a2") }, this.shownConvention.order);
  }

  /** Checks the answers; `record` (a press of Check) stores the score, a URL restore does not. */
  protected check(record: boolean): void {
    const result = this.result();
    let firstBad: HTMLElement | undefined;
    // A wrong toggle answers another question than the angle: the angle is not judged then.
    const toggleWrong = this.posed.kind === "gimbal" && result.fields.locked?.kind === "mistake";
    for (const f of this.fields) {
      const v = result.fields[f.attr];
      if (!v) continue;
      if (toggleWrong && v.kind !== "syntax") {
        this.clearVerdict(f);
        continue;
      }
      this.showVerdict(f, v);
      if (!firstBad && (v.kind === "syntax" || v.kind === "empty")) firstBad = f.input;
    }
    for (const c of this.choices) {
      if (c.group.hidden) continue;
      // An unanswered combination shows under the angle field; the toggle speaks for itself.
      const v = c.attr === "locked" ? result.fields.locked : undefined;
      c.message.textContent = v && v.kind !== "right" ? message(v, this.posed, c.attr) : "";
      c.message.className = messageClass(P, v?.kind === "right" ? "none" : "wrong");
      if (v?.kind === "empty" && !firstBad) firstBad = c.radios[0];
    }
    this.scoreLine(
      result,
      record,
      {
        unreadable: "Not checked yet: every answer must be given, in a form I can read.",
        allRight: result.max === 1 ? "Right." : "All right.",
      },
      () => {
        this.storeAnswers();
      },
    );
    if (record && firstBad) firstBad.focus();
    this.announce(
      [
        this.scoreText.textContent,
        ...this.fields.map((f) => f.message.textContent),
        ...this.choices.map((c) => c.message.textContent),
      ]
        .filter((t) => t !== "")
        .join(" "),
    );
  }

  private showVerdict(f: Field, v: Verdict): void {
    this.verdict(f, message(v, this.posed, f.attr), v.kind === "right", v);
  }

  /* ---------------------------------------------------------------- state */

  protected update(): void {
    const kind = this.kind;
    const seed = this.seed;
    const key = `${kind}/${seed}`;
    const convention = activeConvention();
    const sameProblem = key === this.shownKey && !this.resetting;
    if (sameProblem && sameConvention(convention, this.shownConvention)) return;
    this.shownConvention = convention;
    if (sameProblem) {
      this.pose();
      return;
    }
    const fresh = this.shownKey !== undefined;
    this.shownKey = key;
    this.problem = problemFor(kind, seed);
    this.newProblem(exerciseInterpPurpose(kind));
    if (kind !== this.builtKind) this.buildForm(kind);
    this.posed = problemIn(this.problem, convention.axes);
    this.writeQuestion();
    this.variantLabel.textContent = this.variantWords(seed);
    this.hintList.clear();
    this.clearVerdicts();
    for (const f of this.fields)
      f.input.value = this.answerText(f.attr, f.attr === "deg" ? NO_DEG : NO_ANSWER);
    for (const c of this.choices) {
      const value = this.text(c.attr);
      for (const r of c.radios) r.checked = r.value === value;
    }
    this.syncGimbal();
    // Answers restored from a link are checked again, so the page shows what its sender saw.
    const answered =
      this.posed.kind === "gimbal"
        ? this.lockedAnswer() !== ""
        : this.fields.every((f) => f.input.value !== "");
    if (!fresh && answered) this.check(false);
  }

  private writeQuestion(): void {
    const c = this.shownConvention;
    const note = this.posed.kind === "gimbal" && c.euler !== "YXZ" ? ` ${GIMBAL_ORDER_NOTE}` : "";
    this.given.textContent = `${question(this.posed)}${note}`;
    for (const f of this.fields) f.input.placeholder = f.placeholder.replace("(w, x, y, z)", orderWords());
  }

  /**
   * The same problem in a new convention: its numbers, the open hints and the verdicts written
   * again (conventionChanged wrote the typed answers anew).
   */
  private pose(): void {
    this.posed = problemIn(this.problem, this.shownConvention.axes);
    this.writeQuestion();
    this.hintList.redraw();
    const judged = this.scoreText.textContent !== "";
    this.clearVerdicts();
    if (judged) this.check(false);
  }

  protected override summary(): readonly string[] {
    return summarizeExerciseInterp({
      kind: this.kind,
      variant: this.variantLabel.textContent,
      progress: this.progress,
      hints: this.hintProgress(),
    });
  }

  protected describe(): string {
    return `${this.given.textContent} ${this.scoreText.textContent}`.trim();
  }

  /** The rotations of the solution: the arc, the gimbal's orientation, p, q and slerp, or the members and their mean. */
  protected override solutionRotations(): readonly CodeRotation[] {
    const p = this.problem;
    switch (p.kind) {
      case "shortest-arc":
        return [{ name: "q", q: shortestArcAnswer(p) }];
      case "gimbal": {
        const rad = Math.PI / 180;
        return [{ name: "q", q: fromEuler({ yaw: p.yaw * rad, pitch: p.pitch * rad, roll: p.roll * rad }) }];
      }
      case "short-way": {
        const { p: from, q } = unitPair(p);
        return [
          { name: "p", q: from },
          { name: "q", q },
          { name: "s", q: from, slerp: { to: q, t: p.t } },
        ];
      }
      case "average":
        return [
          ...p.qs.map((q, i) => ({ name: `q${i + 1}`, q: normalize(q) })),
          { name: "mean", q: averageAnswer(p) },
        ];
    }
  }
}

defineWidget("exercise-interp", ExerciseInterp);
