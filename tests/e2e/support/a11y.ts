/**
 * axe-core on built pages, in each of the three themes: contrast in particular differs
 * between them, and the projector theme is the one a whole lecture hall reads. Split over
 * three test files (lessons 1–4, the other lessons, the other pages) so that the two workers share the audit.
 */
import { AxeBuilder } from "@axe-core/playwright";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { nextFrames, openContext, type Watched } from "./browser";
import { gotoReady } from "./settle";
import { withQuery } from "./site";

const TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa"];

// The projector theme is paired with a dark system preference: it must win over the
// preference, and a dark one is the likelier to leak through if it does not.
// The dark theme sets colours and nothing else (custom properties in base.css and the widgets'
// CSS), so there only the rules that read colours can find anything the light theme's full
// audit did not. The projector theme also changes sizes, and gets the full audit. Both are
// switched to on the light audit's page with the toolbar's theme control, as a lecturer
// switches in the hall, once the page has laid itself out again: a ?theme=projector link
// loaded afresh is audited by a11y-deck.e2e.ts (the deck and the presenter view).
const COLOUR_RULES = ["color-contrast", "link-in-text-block"];
const THEMES = [
  { theme: "light", colorScheme: "light", only: undefined },
  { theme: "dark", colorScheme: "dark", only: COLOUR_RULES },
  { theme: "projector", colorScheme: "dark", only: undefined },
] as const;

/** The audit of every built page that `which` keeps. */
export function auditPages(which: (path: string) => boolean): void {
  describe.each(inject("pages").filter(which))("%s", (path) => {
    // One browser context per page, loaded afresh for each theme with the system preference
    // switched first: what a new visit in that setting sees, without a context made each time.
    let open: Watched;
    beforeAll(async () => {
      open = await openContext();
    });
    afterAll(async () => {
      await open.close();
    });

    it.each(THEMES)(
      "has no axe violation (WCAG 2.2 AA) in the $theme theme",
      async ({ theme, colorScheme, only }) => {
        const { page } = open;
        await page.emulateMedia({ colorScheme });
        const switchable =
          theme !== "light" &&
          (await page.evaluate(() => document.documentElement.dataset.theme)) !== undefined &&
          (await page.locator('select[name="theme"]').count()) > 0;
        if (switchable) {
          // On the last audit's page, the reader's own switch (the toolbar's theme control) is
          // what a visit in the theme shows, without loading the whole lesson again.
          await page.selectOption('select[name="theme"]', theme);
          await page.waitForFunction((t) => document.documentElement.dataset.theme === t, theme);
          // The projector's larger type may bring fonts of its own, and moves every box.
          await page.evaluate(() => document.fonts.ready.then(() => undefined));
          await nextFrames(page);
        } else {
          await gotoReady(page, withQuery(path, `theme=${theme}`));
        }
        // withRules and withTags each set the whole run: one or the other, never both.
        const axe = new AxeBuilder({ page });
        const results = await (only ? axe.withRules([...only]) : axe.withTags(TAGS)).analyze();
        const violations = results.violations.map(
          (v) =>
            `${v.id} (${v.impact ?? "?"}): ${v.help} — ${v.nodes
              .slice(0, 8)
              .map((n) => n.target.map(String).join(" "))
              .join(" | ")}${v.nodes.length > 8 ? ` … ${v.nodes.length} in all` : ""}`,
        );
        expect(violations).toEqual([]);
        // Otherwise the audit above checked some other theme's colours.
        expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe(theme);
      },
    );
  });
}
