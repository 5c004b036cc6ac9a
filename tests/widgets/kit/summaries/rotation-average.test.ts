import { describe, expect, it } from "vitest";
import type { Quat } from "../../../../src/math/quat";
import { IDENTITY, neg } from "../../../../src/math/quat";
import type { Preset } from "../../../../src/widgets/rotation-average/cluster";
import { countOtherSide, meansOf, presetMembers } from "../../../../src/widgets/rotation-average/cluster";
import { START_VIEW } from "../../../../src/widgets/rotation-average/layout";
import { summarizeRotationAverage } from "../../../../src/widgets/kit/summaries/rotation-average";

/** The facts as the widget gathers them. */
function said(members: Quat[], view: Quat = START_VIEW, selected = 0): string[] {
  const m = meansOf(members);
  return summarizeRotationAverage({
    markley: m.markley,
    between: m.between,
    spread: m.spread,
    otherSide: countOtherSide(members, m.markley),
    members: members.length,
    selected,
    selectedQuat: members[selected] ?? IDENTITY,
    view,
  });
}

const preset = (p: Preset): Quat[] => presetMembers(p);

describe("summarizeRotationAverage", () => {
  it("says the tight cluster: the two means agree, every member on the mean's side", () => {
    expect(said(preset("tight"))).toEqual([
      "Markley's mean (teal) points its nose down and toward you, its fin toward you and up.",
      "The naive mean (magenta) agrees with Markley's.",
      "All 6 members are on the mean's side.",
      "Every member is within 8° of Markley's mean.",
      "Member 1, which the arrow keys turn, points its nose down and toward you.",
    ]);
  });

  it("says the straddling cluster breaks the naive mean, and how many members are stored as −q", () => {
    const s = said(preset("straddle"));
    expect(s[0]).toBe(said(preset("tight"))[0]);
    expect(s.slice(1, 3)).toEqual([
      "The naive mean (magenta) is 180° off Markley's: adding q and −q cancels, so it is wrong.",
      "3 of 6 members are stored as −q.",
    ]);
  });

  it("says one member of the wide cluster stored as −q throws the naive mean 24° off", () => {
    const members = preset("wide");
    members[2] = neg(members[2] ?? IDENTITY);
    const s = said(members);
    expect(s[1]).toBe(
      "The naive mean (magenta) is 24° off Markley's: adding q and −q cancels, so it is wrong.",
    );
    expect(s[2]).toBe("1 of 6 members is stored as −q.");
    expect(s[3]).toBe("Every member is within 50° of Markley's mean.");
  });

  it("says a naive mean that cancels to nothing does not exist, and the member chosen", () => {
    const members = Array.from({ length: 6 }, (_, i) => (i % 2 === 1 ? neg(IDENTITY) : IDENTITY));
    expect(said(members, IDENTITY, 1)).toEqual([
      "Markley's mean (teal) points its nose straight toward you, its fin straight up.",
      "The naive mean (magenta) does not exist: the members' components cancel out.",
      "3 of 6 members are stored as −q.",
      "Every member has the mean's orientation.",
      "Member 2, which the arrow keys turn, points its nose straight toward you.",
    ]);
  });
});
