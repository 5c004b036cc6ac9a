/**
 * Presentation mode (`html.presenting`): one section at a time, full screen when allowed.
 * The keys are decided in present-keys.ts; this module applies them to the page and keeps
 * the presenter view in step through the BroadcastChannel.
 */
import { WidgetElement } from "../widgets/base";
import type { KeyAction, TargetKind } from "./present-keys";
import { decideKey } from "./present-keys";
import {
  indexOfSection,
  isWhereMessage,
  lessonSections,
  openChannel,
  pageSlug,
  parseGoto,
  showAll,
  showOnly,
} from "./sections";
import { showQr } from "./share";
import { currentSectionId, replaceHash, splitQuery, stringifyQuery } from "../core/url-state";

const TEXT_INPUTS = new Set(["text", "search", "email", "url", "tel", "password", "number", "date", "time"]);

export function targetKind(target: EventTarget | null): TargetKind {
  if (!(target instanceof HTMLElement)) return "other";
  if (target.isContentEditable || target instanceof HTMLTextAreaElement) return "text";
  if (target instanceof HTMLInputElement) {
    if (target.type === "range") return "range";
    return TEXT_INPUTS.has(target.type) ? "text" : "control";
  }
  if (target.closest("[data-keeps-arrows]")) return "widget";
  if (target instanceof HTMLSelectElement || target instanceof HTMLButtonElement) return "control";
  if (target.closest('[role="slider"], [role="listbox"], [role="grid"], [role="menu"]')) return "widget";
  return "other";
}

export interface Presentation {
  enter(): void;
  goto(id: string, broadcast?: boolean): void;
}

export function setupPresentation(startPresenting: boolean): Presentation | undefined {
  const sections = lessonSections();
  const root = document.documentElement;
  if (sections.length === 0) return undefined;
  const channel = openChannel();
  let index = indexOfSection(sections, currentSectionId());

  const presenting = (): boolean => root.classList.contains("presenting");

  const show = (i: number, broadcast: boolean): void => {
    index = Math.min(sections.length - 1, Math.max(0, i));
    const section = sections[index];
    if (!section) return;
    if (presenting()) {
      showOnly(sections, index);
      window.scrollTo(0, 0);
    }
    replaceHash(section.id);
    if (broadcast) channel?.postMessage({ type: "goto", page: pageSlug(), section: section.id });
  };

  const enter = (fromUserGesture: boolean): void => {
    if (presenting()) return;
    index = indexOfSection(sections, currentSectionId());
    root.classList.add("presenting");
    show(index, true);
    // Browsers refuse full screen without a key press or click (so not for ?present on
    // load), and say so in the console: there the page simply fills the window.
    if (fromUserGesture) root.requestFullscreen().catch(() => undefined);
  };

  const leave = (): void => {
    root.classList.remove("presenting", "blanked");
    showAll(sections);
    if (document.fullscreenElement) document.exitFullscreen().catch(() => undefined);
    sections[index]?.scrollIntoView({ block: "start" });
  };

  const widgetsOfCurrent = (): WidgetElement[] =>
    [...(sections[index]?.querySelectorAll("*") ?? [])].filter(
      (el): el is WidgetElement => el instanceof WidgetElement,
    );

  const move = (direction: 1 | -1): void => {
    // A widget with steps (an animation in stages) takes the key before the slide changes.
    for (const w of widgetsOfCurrent()) {
      if (w.step(direction)) {
        // The audience must see what the step changed: a widget below the fold is brought in.
        const box = w.getBoundingClientRect();
        if (box.top < 0 || box.bottom > window.innerHeight) {
          const smooth = !window.matchMedia("(prefers-reduced-motion: reduce)").matches;
          w.scrollIntoView({
            block: box.height > window.innerHeight ? "start" : "center",
            behavior: smooth ? "smooth" : "instant",
          });
        }
        return;
      }
    }
    show(index + direction, true);
  };

  const openPresenterView = (): void => {
    const query = splitQuery(location.search).filter(([k]) => k !== "present" && k !== "presenter");
    const search = stringifyQuery([...query, ["presenter", ""]]);
    const hash = sections[index]?.id ?? "";
    window.open(`${location.pathname}${search}#${hash}`, "rotations-presenter", "popup,width=900,height=640");
  };

  const act = (action: KeyAction): void => {
    switch (action) {
      case "enter":
        enter(true);
        break;
      case "leave":
        leave();
        break;
      case "next":
        move(1);
        break;
      case "prev":
        move(-1);
        break;
      case "fullscreen":
        if (document.fullscreenElement) document.exitFullscreen().catch(() => undefined);
        else root.requestFullscreen().catch(() => undefined);
        break;
      case "blank":
        root.classList.add("blanked");
        break;
      case "unblank":
        root.classList.remove("blanked");
        break;
      case "presenter":
        openPresenterView();
        break;
      case "qr":
        void showQr();
        break;
      case "none":
        break;
    }
  };

  document.addEventListener("keydown", (e) => {
    // A dialog's Escape, an IME composition or a widget's own handling come first.
    if (e.defaultPrevented || e.isComposing) return;
    if (document.querySelector("dialog[open]")) return;
    const action = decideKey(
      e.key,
      targetKind(e.target),
      { presenting: presenting(), blanked: root.classList.contains("blanked") },
      { ctrl: e.ctrlKey, meta: e.metaKey, alt: e.altKey },
    );
    if (action === "none") return;
    e.preventDefault();
    act(action);
  });

  channel?.addEventListener("message", (e: MessageEvent<unknown>) => {
    if (isWhereMessage(e.data, pageSlug())) {
      const id = sections[index]?.id;
      if (id !== undefined) channel.postMessage({ type: "goto", page: pageSlug(), section: id });
      return;
    }
    const msg = parseGoto(e.data);
    if (!msg || msg.page !== pageSlug()) return;
    const i = sections.findIndex((s) => s.id === msg.section);
    if (i >= 0 && i !== index) show(i, false);
  });

  // A link to a section (#why) followed while presenting shows that section.
  window.addEventListener("hashchange", () => {
    const id = currentSectionId();
    const i = id === undefined ? -1 : sections.findIndex((s) => s.id === id);
    if (i >= 0 && i !== index) show(i, true);
  });

  addCornerControls();
  if (startPresenting) enter(false);
  return {
    enter: () => {
      enter(true);
    },
    goto: (id: string, broadcast = true) => {
      show(indexOfSection(sections, id), broadcast);
    },
  };
}

/**
 * A small, faint QR button in a corner of the slide (CSS shows it only while presenting):
 * for a lecturer with a mouse who does not know the Q key.
 */
function addCornerControls(): void {
  if (document.querySelector(".present-corner")) return;
  const corner = document.createElement("div");
  corner.className = "present-corner";
  const qr = document.createElement("button");
  qr.type = "button";
  qr.className = "present-qr";
  qr.textContent = "QR";
  qr.setAttribute("aria-label", "QR code of this slide");
  qr.title = "QR code of this slide (Q)";
  qr.addEventListener("click", () => {
    void showQr();
  });
  corner.append(qr);
  document.body.append(corner);
}

export function addPresentButton(toolbar: HTMLElement, presentation: Presentation): void {
  const button = document.createElement("button");
  button.type = "button";
  button.className = "toolbar-present";
  button.textContent = "Present";
  button.title = "Presentation mode (P); Esc leaves";
  button.addEventListener("click", () => {
    presentation.enter();
  });
  toolbar.append(button);
}
