// @vitest-environment happy-dom
import { describe, expect, it } from "vitest";
import {
  deckSlides,
  indexOfSlide,
  resetReveals,
  revealItems,
  showAllSlides,
  showSlide,
  slideStepPosition,
  stepSlide,
} from "../../src/shell/deck";
import { deckScale } from "../../src/shell/present";
import { overviewMove, slideExcerpt } from "../../src/shell/overview";
import { presenterPanelWidth, presenterScale } from "../../src/shell/presenter";
import { isMoveMessage, parseGoto } from "../../src/shell/sections";

function page(): HTMLElement {
  const main = document.createElement("main");
  main.innerHTML = `
    <section class="lesson-section" id="intro" data-title="Title"><div class="slide" data-slide="intro"><h1>Title</h1></div></section>
    <section class="lesson-section" id="why" data-title="Why">
      <div class="slide" data-slide="why"><h2>Why</h2><p>Prose.</p></div>
      <div class="slide" data-slide="why.2" id="why.2"><p class="slide-title">Why</p>
        <div class="steps"><ul><li>one</li><li>two</li></ul><p>three</p></div>
        <aside class="notes" hidden>A note.</aside>
      </div>
    </section>`;
  document.body.replaceChildren(main);
  return main;
}

describe("the deck's slides", () => {
  it("are the build's .slide blocks in order, each knowing its section", () => {
    page();
    const slides = deckSlides();
    expect(slides.map((s) => s.id)).toEqual(["intro", "why", "why.2"]);
    expect(slides.map((s) => s.section.id)).toEqual(["intro", "why", "why"]);
  });

  it("a hash names a slide, or a section (its first slide); anything else is the first slide", () => {
    page();
    const slides = deckSlides();
    expect(indexOfSlide(slides, "why.2")).toBe(2);
    expect(indexOfSlide(slides, "why")).toBe(1);
    expect(indexOfSlide(slides, "nowhere")).toBe(0);
    expect(indexOfSlide(slides, undefined)).toBe(0);
  });

  it("one slide and its section are shown at a time; leaving shows all again", () => {
    page();
    const slides = deckSlides();
    showSlide(slides, 2);
    expect(slides.map((s) => s.el.hidden)).toEqual([true, true, false]);
    expect(slides.map((s) => s.section.hidden)).toEqual([true, false, false]);
    showAllSlides(slides);
    expect(slides.map((s) => s.el.hidden || s.section.hidden)).toEqual([false, false, false]);
  });

  it("a :::steps block is revealed a list item (or a block) per press, and hidden again backwards", () => {
    page();
    const slide = deckSlides()[2]!.el;
    expect(revealItems(slide).map((e) => e.textContent)).toEqual(["one", "two", "three"]);
    resetReveals(slide, false);
    expect(slideStepPosition(slide)).toEqual({ at: 0, of: 3 });
    expect([stepSlide(slide, 1), stepSlide(slide, 1), stepSlide(slide, 1), stepSlide(slide, 1)]).toEqual([
      true,
      true,
      true,
      false,
    ]);
    expect(slideStepPosition(slide)).toEqual({ at: 3, of: 3 });
    expect(stepSlide(slide, -1)).toBe(true);
    expect(revealItems(slide).map((e) => e.dataset.step)).toEqual(["shown", "shown", "hidden"]);
    // Arriving back from the next slide, everything is shown, as it was left.
    resetReveals(slide, true);
    expect(slideStepPosition(slide)).toEqual({ at: 3, of: 3 });
  });

  it("a slide with nothing to reveal has no step counter and gives every press to the deck", () => {
    page();
    const slide = deckSlides()[1]!.el;
    expect(slideStepPosition(slide)).toBeUndefined();
    expect(stepSlide(slide, 1)).toBe(false);
    expect(stepSlide(slide, -1)).toBe(false);
  });
});

describe("the stage's scale", () => {
  it("fits 1280×720 to the window uniformly, letterboxed at 4:3", () => {
    expect(deckScale(1280, 720)).toBe(1);
    expect(deckScale(1920, 1080)).toBe(1.5);
    expect(deckScale(1024, 768)).toBe(0.8);
    expect(deckScale(390, 844)).toBeCloseTo(390 / 1280);
  });

  it("in the presenter view, fits the room the panel leaves", () => {
    expect(presenterPanelWidth(900)).toBe(300);
    expect(presenterPanelWidth(600)).toBe(260);
    expect(presenterPanelWidth(1920)).toBe(420);
    const s = presenterScale(900, 640);
    expect(1280 * s).toBeLessThanOrEqual(900 - 300 - 24);
    expect(720 * s).toBeLessThanOrEqual(640 - 24);
  });
});

describe("the overview", () => {
  it("arrows move through the grid as laid out, and stop at its edges", () => {
    expect(overviewMove("ArrowRight", 0, 10, 4)).toBe(1);
    expect(overviewMove("ArrowDown", 1, 10, 4)).toBe(5);
    expect(overviewMove("ArrowDown", 7, 10, 4)).toBe(7);
    expect(overviewMove("ArrowUp", 2, 10, 4)).toBe(2);
    expect(overviewMove("ArrowLeft", 0, 10, 4)).toBe(0);
    expect(overviewMove("End", 0, 10, 4)).toBe(9);
    expect(overviewMove("Home", 6, 10, 4)).toBe(0);
  });

  it("a card's words are the slide's own, without its notes or repeated title", () => {
    page();
    expect(slideExcerpt(deckSlides()[2]!.el)).toBe("one two three");
  });
});

describe("the presenter view's messages", () => {
  it("a goto carries the slide and its steps; malformed steps are dropped", () => {
    expect(parseGoto({ type: "goto", page: "p", section: "why.2", steps: "2/5" })).toEqual({
      type: "goto",
      page: "p",
      section: "why.2",
      steps: "2/5",
    });
    expect(parseGoto({ type: "goto", page: "p", section: "why", steps: "<b>" })?.steps).toBe("");
    expect(parseGoto({ type: "goto", page: "p", section: "why" })?.steps).toBe("");
  });

  it("a move is a press of the projected window: ±1 only, for this page only", () => {
    expect(isMoveMessage({ type: "move", page: "p", direction: 1 }, "p")).toBe(1);
    expect(isMoveMessage({ type: "move", page: "p", direction: -1 }, "p")).toBe(-1);
    expect(isMoveMessage({ type: "move", page: "q", direction: 1 }, "p")).toBeUndefined();
    expect(isMoveMessage({ type: "move", page: "p", direction: 5 }, "p")).toBeUndefined();
    expect(isMoveMessage("move", "p")).toBeUndefined();
  });
});
