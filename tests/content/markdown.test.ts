import { describe, expect, it } from "vitest";
import { ContentError, renderDoc, renderInline, slugify } from "../../src/content/markdown";

const FM = `---
title: A lesson
summary: What it is about.
goals:
  - Learn a thing.
wishes: [compact]
---
`;

/** The ContentError that rendering `body` (after 7 lines of front matter) throws. */
function errorOf(body: string, options = {}): ContentError {
  try {
    renderDoc(FM + body, "lessons/99-test.md", options);
  } catch (e) {
    if (e instanceof ContentError) return e;
    throw e;
  }
  throw new Error("rendered without an error");
}

describe("math", () => {
  it("renders $…$ and $$…$$ with KaTeX at build time, MathML kept for screen readers", () => {
    const doc = renderDoc(
      `${FM}\nInline $i^2 = -1$ here.\n\n$$\ne^{i\\theta} = \\cos\\theta + i\\sin\\theta\n$$\n`,
      "x.md",
    );
    const html = doc.sections[0]!.html;
    expect(html).toContain('class="katex"');
    expect(html).toContain('class="katex-display"');
    expect(html.match(/<math/gu)?.length).toBe(2);
    expect(html).not.toContain("$");
  });

  it("a broken formula fails with its file and line, counting the front matter", () => {
    const e = errorOf("\nFirst paragraph.\n\nSecond, with $\\frac{1}{$ broken.\n");
    expect(e.file).toBe("lessons/99-test.md");
    // Front matter is lines 1–7; the body's line 4 is file line 11.
    expect(e.line).toBe(11);
    expect(e.message).toMatch(/^lessons\/99-test\.md:11: KaTeX cannot typeset/u);
  });

  it("finds the line of a formula on the third line of a paragraph", () => {
    expect(errorOf("\nOne\ntwo\nthree $\\badmacro$\n").line).toBe(11);
  });

  it("a broken display formula names the line where it starts", () => {
    expect(errorOf("\n$$\n\\left( x\n$$\n").line).toBe(9);
  });

  it("money is not math: a $ followed by a space stays text", () => {
    const doc = renderDoc(`${FM}\nIt costs $ 5 and $ 6.\n`, "x.md");
    expect(doc.sections[0]!.html).toContain("$ 5 and $ 6");
  });

  it("an escaped \\$ is a literal dollar", () => {
    const doc = renderDoc(`${FM}\nA \\$ sign.\n`, "x.md");
    expect(doc.sections[0]!.html).toContain("A $ sign.");
  });
});

describe("widgets", () => {
  it("checks a widget against the schema and keeps it, with a text fallback and an id", () => {
    const doc = renderDoc(`${FM}\n<quat-calculator p="1,0,0,0" op="mul"></quat-calculator>\n`, "x.md");
    const html = doc.sections[0]!.html;
    expect(html).toMatch(/<quat-calculator id="quat-calculator" p="1,0,0,0" op="mul">/u);
    expect(html).toContain('class="widget-fallback"');
    expect(doc.widgets).toEqual([{ name: "quat-calculator", id: "quat-calculator", line: 9 }]);
  });

  it("an exercise's fallback says what its own kind asks, not every kind's", () => {
    const doc = renderDoc(`${FM}\n<exercise-interp id="g" kind="gimbal"></exercise-interp>\n`, "x.md");
    const html = doc.sections[0]!.html;
    expect(html).toContain(
      "A checked exercise (lesson 6): whether a yaw, pitch and roll are in gimbal lock, and what is left.",
    );
    expect(html).not.toMatch(/lesson 5|lesson 7|lesson 8|slerp/u);
  });

  it("an unknown widget fails the build with file and line", () => {
    const e = errorOf("\nText.\n\n<complex-plain></complex-plain>\n");
    expect(e.line).toBe(11);
    expect(e.message).toMatch(/unknown widget <complex-plain>/u);
  });

  it("an unknown attribute fails, listing the ones the widget takes", () => {
    expect(errorOf('\n<gimbal-lock yew="10"></gimbal-lock>\n').message).toMatch(
      /no attribute "yew".*yaw, pitch, roll/u,
    );
  });

  it("a malformed value fails with the parser's own words", () => {
    const e = errorOf('\n<rotate-vector q="(1, 2, 3"></rotate-vector>\n');
    expect(e.line).toBe(9);
    expect(e.message).toMatch(/q="\(1, 2, 3">: .*never closed/u);
  });

  it("a zero vector where a direction is needed fails", () => {
    expect(errorOf('\n<shortest-arc a="0,0,0"></shortest-arc>\n').message).toMatch(/zero vector/u);
  });

  it("an angle out of range fails", () => {
    expect(errorOf('\n<gimbal-lock pitch="400"></gimbal-lock>\n').message).toMatch(/outside/u);
  });

  it("two widgets with one id fail: their URL keys would collide", () => {
    expect(
      errorOf("\n<hamilton-table></hamilton-table>\n\n<hamilton-table></hamilton-table>\n").message,
    ).toMatch(/two widgets on this page have the id "hamilton-table"/u);
  });

  it("a widget inside a sentence fails: widgets stand on their own lines", () => {
    expect(errorOf("\nSee <hamilton-table></hamilton-table> here.\n").message).toMatch(/lines of its own/u);
  });
});

describe("sections, notes, links", () => {
  const body = `
Intro text.

## Why this lecture {#why}

Because.

:::notes
Say **this** aloud.
:::

## Second part

More, see [lesson 2](02-quaternion-algebra.md#rules).
`;

  it("splits at ## into sections, with {#id} or a slug of the heading", () => {
    const doc = renderDoc(FM + body, "x.md");
    expect(doc.sections.map((s) => [s.id, s.title])).toEqual([
      ["intro", "A lesson"],
      ["why", "Why this lecture"],
      ["second-part", "Second part"],
    ]);
    expect(doc.sections[1]!.html).toContain('<h2 id="why-h">Why this lecture</h2>');
  });

  it("keeps speaker notes out of the section body", () => {
    const doc = renderDoc(FM + body, "x.md");
    expect(doc.sections[1]!.html).not.toContain("aloud");
    expect(doc.sections[1]!.notesHtml).toContain("Say <strong>this</strong> aloud.");
  });

  it("rewrites links to lessons and records them for checking", () => {
    const doc = renderDoc(FM + body, "x.md");
    expect(doc.sections[2]!.html).toContain('href="02-quaternion-algebra.html#rules"');
    expect(doc.links).toEqual([{ target: "02-quaternion-algebra", hash: "rules", line: 21 }]);
  });

  it("opens https references apart from the course, and refuses other schemes", () => {
    const doc = renderDoc(`${FM}\nSee [this](https://example.com/a).\n`, "x.md");
    expect(doc.sections[0]!.html).toContain(
      '<a href="https://example.com/a" rel="external noopener noreferrer" target="_blank" class="external">this</a>',
    );
    expect(errorOf("\nSee [this](ftp://example.com/x).\n").message).toMatch(/only http\(s\): and mailto:/u);
  });

  it("two sections with one id fail", () => {
    expect(errorOf("\n## A {#a}\n\n## B {#a}\n").message).toMatch(/two sections have the id "a"/u);
  });

  it("an unclosed notes block fails with its line", () => {
    expect(errorOf("\n:::notes\nnever closed\n").line).toBe(9);
  });

  it("an erratum block needs a renderer that knows the id", () => {
    const doc = renderDoc(`${FM}\n:::erratum melax\n:::\n`, "x.md", {
      erratum: (id: string) => `<aside>${id}</aside>`,
    });
    expect(doc.sections[0]!.html).toContain("<aside>melax</aside>");
    expect(doc.errata).toEqual(["melax"]);
    expect(
      errorOf("\n:::erratum nope\n:::\n", {
        erratum: () => {
          throw new Error("no erratum nope");
        },
      }).message,
    ).toMatch(/no erratum nope/u);
  });
});

describe("front matter", () => {
  it("is required, with a title and a summary", () => {
    expect(() => renderDoc("# No front matter\n", "x.md")).toThrow(/front matter/u);
    expect(() => renderDoc("---\ntitle: T\n---\n", "x.md")).toThrow(/"summary"/u);
  });

  it("knows only the four wishes", () => {
    expect(() => renderDoc("---\ntitle: T\nsummary: S\nwishes: [speed]\n---\n", "x.md")).toThrow(
      /unknown wish "speed"/u,
    );
  });
});

describe("helpers", () => {
  it("slugify makes ids from headings, accents dropped", () => {
    expect(slugify("Euler's formula: e^{iθ}")).toBe("euler-s-formula-e-iθ");
    expect(slugify("Rotación")).toBe("rotacion");
  });

  it("renderInline typesets math without a paragraph", () => {
    const html = renderInline("the norm $|q| = 1$");
    expect(html.startsWith("the norm <span")).toBe(true);
  });
});

describe("slides", () => {
  const slidesOf = (body: string) => renderDoc(FM + body, "x.md").sections;

  it("a section is one slide; each --- line inside it starts another, and the line itself is not shown", () => {
    const [intro, why] = slidesOf("\nIntro.\n\n## Why {#why}\n\nFirst.\n\n---\n\nSecond.\n\n---\n\nThird.\n");
    expect(intro!.slides).toHaveLength(1);
    // The heading stays on the section's first slide.
    expect(why!.slides.map((s) => s.html.replace(/<[^>]+>|\s/gu, ""))).toEqual([
      "WhyFirst.",
      "Second.",
      "Third.",
    ]);
    expect(why!.html).not.toContain("<hr");
    expect(why!.html).toContain("Second.");
  });

  it("notes belong to the slide they are written in", () => {
    const [, s] = slidesOf("\n## S\n\nA.\n\n:::notes\nNote A.\n:::\n\n---\n\nB.\n\n:::notes\nNote B.\n:::\n");
    expect(s!.slides.map((p) => p.notesHtml.replace(/<[^>]+>|\s/gu, ""))).toEqual(["NoteA.", "NoteB."]);
    expect(s!.slides[0]!.html).not.toContain("Note");
  });

  it(":::slide is hidden from the reading view, :::reading from the slide, :::steps is in both", () => {
    const [, s] = slidesOf(
      "\n## S\n\n:::slide\n- terse\n:::\n\n:::reading\nLong prose.\n:::\n\n:::steps\n- one\n- two\n:::\n",
    );
    const html = s!.html;
    expect(html).toMatch(/<div class="slide-only" hidden>\s*<ul>\s*<li>terse/u);
    expect(html).toMatch(/<div class="reading-only">\s*<p>Long prose\./u);
    expect(html).toMatch(/<div class="steps">\s*<ul>\s*<li>one<\/li>\s*<li>two/u);
  });

  it("a slide break inside a block is refused with its line, and so is an unknown block", () => {
    const e = errorOf("\n## S\n\n:::reading\nA.\n\n---\n\nB.\n:::\n");
    expect(e.message).toMatch(/slide break/u);
    expect(e.line).toBe(14);
    expect(errorOf("\n## S\n\n:::slides\nA.\n:::\n").message).toMatch(/:::slide, :::reading, :::steps/u);
  });
});

describe("blocks inside blocks", () => {
  it("an erratum inside :::reading ends at its own ::: line, and the reading block at the next", () => {
    const doc = renderDoc(
      FM + "\n## S\n\n:::reading\nBefore.\n\n:::erratum e1\n:::\n\nAfter.\n:::\n\nOn both.\n",
      "x.md",
      {
        erratum: (id) => `<aside class="erratum" data-id="${id}"></aside>`,
      },
    );
    const html = doc.sections[1]!.html;
    expect(html).toMatch(
      /<div class="reading-only">\s*<p>Before\.<\/p>\s*<aside class="erratum" data-id="e1"><\/aside>\s*<p>After\.<\/p>\s*<\/div>\s*<p>On both\./u,
    );
    expect(doc.errata).toEqual(["e1"]);
  });

  it("an unclosed outer block is still refused", () => {
    expect(errorOf("\n## S\n\n:::reading\nA.\n\n:::notes\nN.\n:::\n").message).toMatch(/never closed/u);
  });
});
