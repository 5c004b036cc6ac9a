/** The embed guide's iframe heights table (section #iframe-fixed): widget → height in px. */
export function guideHeights(text: string): Map<string, number> {
  const start = text.indexOf("| What you embed | Height |");
  const out = new Map<string, number>();
  if (start < 0) return out;
  for (const line of text.slice(start).split("\n")) {
    if (!line.startsWith("|")) break;
    const m = /^\| `([a-z-]+)` \| (\d+) \|/u.exec(line);
    if (m) out.set(m[1]!, Number(m[2]));
  }
  return out;
}
