import { describe, expect, it } from "vitest";
import { PRESETS, quatToConvention } from "../../../../src/math/convention";
import type { Quat } from "../../../../src/math/quat";
import { IDENTITY } from "../../../../src/math/quat";
import type { Angles } from "../../../../src/widgets/convention-table/facts";
import { MISTAKE_IDS, meant, mistakes } from "../../../../src/widgets/convention-table/facts";
import { START_VIEW } from "../../../../src/widgets/convention-table/scene";
import {
  CONVENTION_TABLE_KEYS,
  mistakeLabel,
  mistakeText,
  offLabel,
  summarizeConventionTable,
  tableCaption,
} from "../../../../src/widgets/kit/summaries/convention-table";

const LESSON: Angles = { yaw: 60, pitch: 30, roll: 45 };

function facts(a: Angles, view: Quat = IDENTITY) {
  const q = meant(a);
  return mistakes(a).map((m) => ({ ...m, meant: q, view }));
}

function said(a: Angles, view: Quat = IDENTITY, activeName = "This course"): string[] {
  return summarizeConventionTable({ angles: a, meant: meant(a), activeName, mistakes: facts(a, view), view });
}

describe("summarizeConventionTable", () => {
  it("says the lesson's rotation, the row in use and how far off each mistake is, and where its nose went", () => {
    expect(said(LESSON, IDENTITY, "Unity")).toEqual([
      "Yaw 60°, pitch 30°, roll 45°: nose to the right, down and slightly toward you, top toward you and up.",
      "The table writes it in each convention; the highlighted row is Unity, the one in use.",
      "Mistake 1, w last read as w first: off by 91°, nose to the right and toward you.",
      // The mirror flips the nose's x and y, keeps its z.
      "Mistake 2, Unity, not converted: off by 129°, nose to the left, up and slightly toward you.",
      "Mistake 3, three.js's 'XYZ': off by 30°, nose to the right and slightly toward you.",
    ]);
  });

  it("says a mistake that happens to do no harm: a pure yaw in the wrong order, no turn at all in Unity", () => {
    expect(said({ yaw: 40, pitch: 0, roll: 0 }).slice(3)).toEqual([
      "Mistake 2, Unity, not converted: off by 80°, nose toward you and to the left.",
      "Mistake 3, three.js's 'XYZ': no harm here, the same pose.",
    ]);
    expect(said({ yaw: 0, pitch: 0, roll: 0 }).slice(2)).toEqual([
      // three.js's identity (0, 0, 0, 1) read w first is a half turn about z.
      "Mistake 1, w last read as w first: off by 180°, nose straight toward you.",
      "Mistake 2, Unity, not converted: no harm here, the same pose.",
      "Mistake 3, three.js's 'XYZ': no harm here, the same pose.",
    ]);
  });

  it("says directions as the turned view shows them", () => {
    expect(said(LESSON, START_VIEW)[0]).not.toEqual(said(LESSON)[0]);
  });
});

describe("mistakeText", () => {
  it("says what each mistake does to the lesson's aeroplane, as the widget's starting view shows it", () => {
    const wLast = quatToConvention(meant(LESSON), PRESETS.three);
    expect(facts(LESSON, START_VIEW).map((m) => mistakeText(m, LESSON, wLast))).toEqual([
      "three.js writes this rotation (0.3919, 0.3604, 0.2006, 0.8224), w last; typed into a w-first API (the slides, R's as.Q4) x is read as w, y as x, z as y and w as z, and it is still a unit quaternion, so nothing complains. The pose is off by 91°: its nose points toward you and slightly to the right instead of down, toward you and slightly to the right.",
      "Unity's axes are left-handed: its z points away from you. The course's x, y, z, w used there unconverted give the mirror image of the rotation: yaw and pitch turn the other way, roll the same way. The pose is off by 129°: its nose points to the left and slightly up instead of down, toward you and slightly to the right.",
      "new THREE.Euler(30°, 60°, 45°) takes the same angles about the same axes, but its default order 'XYZ' turns about X first; this course turns about Y first ('YXZ'). The pose is off by 30°: its nose points toward you, to the right and down instead of down, toward you and slightly to the right.",
    ]);
  });
});

describe("the widget's other words", () => {
  it("names the rotation in the caption, and each mistake over its aeroplane", () => {
    expect(tableCaption({ yaw: -12.5, pitch: 0, roll: 90 })).toBe(
      "The rotation yaw −12.5°, pitch 0°, roll 90° of this course (turns about Y, then X, then Z), written in each convention",
    );
    expect(offLabel(29.74)).toBe("off by 30°");
    expect(MISTAKE_IDS.map((id) => mistakeLabel(id).join(""))).toEqual([
      "1. w last read as w first",
      "2. Unity, not converted",
      "3. three.js's 'XYZ'",
    ]);
  });

  it("lists the view's keys and the sliders' for the keyboard help", () => {
    expect(CONVENTION_TABLE_KEYS.map((k) => k.keys)).toEqual(["Arrow keys", "Home, End", "N"]);
  });
});
