// Type-aware linting. typescript-eslint needs TypeScript 5.9/6.0 (7 breaks it), hence the pin.
import js from "@eslint/js";
import tseslint from "typescript-eslint";
import globals from "globals";

export default tseslint.config(
  { ignores: ["node_modules", "dist", "dist-*", "coverage", "test-results"] },
  js.configs.recommended,
  ...tseslint.configs.strictTypeChecked,
  {
    languageOptions: {
      globals: { ...globals.browser, ...globals.node },
      parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname },
    },
    rules: {
      "@typescript-eslint/no-explicit-any": "error",
      "@typescript-eslint/restrict-template-expressions": ["error", { allowNumber: true }],
      "@typescript-eslint/no-non-null-assertion": "off",
    },
  },
  {
    // The math module is pure: no DOM, no three.js, no KaTeX.
    files: ["src/math/**/*.ts"],
    rules: {
      "no-restricted-imports": ["error", { patterns: ["three", "three/*", "katex", "katex/*", "../*"] }],
      "no-restricted-globals": ["error", "window", "document", "navigator", "localStorage"],
    },
  },
  // The layers go one way: math and scene at the bottom, then core (the schema and URL codec,
  // notices, lazy KaTeX, progress), then the widgets, then lms and shell on top. A widget
  // that reached into the shell, or into another widget, could not be embedded, tested or
  // translated on its own; shared widget code belongs in src/widgets/kit.
  {
    files: ["src/core/**/*.ts", "src/scene/**/*.ts"],
    rules: {
      "no-restricted-imports": [
        "error",
        {
          patterns: [
            {
              regex: "/(widgets|shell|lms|content)(/|$)",
              message: "core and scene sit below widgets, lms, shell and content.",
            },
          ],
        },
      ],
    },
  },
  {
    files: ["src/widgets/**/*.ts"],
    rules: {
      "no-restricted-imports": [
        "error",
        {
          patterns: [
            {
              regex: "/(shell|lms)(/|$)",
              message: "Widgets sit below the shell and lms: use src/core for services.",
            },
          ],
        },
      ],
    },
  },
  {
    // A file inside one widget's folder (or the kit) imports its own folder, the kit, the
    // widget base and the layers below; never another widget's folder.
    files: ["src/widgets/*/**/*.ts"],
    rules: {
      "no-restricted-imports": [
        "error",
        {
          patterns: [
            {
              regex: "/(shell|lms)(/|$)",
              message: "Widgets sit below the shell and lms: use src/core for services.",
            },
            {
              regex: "^\\.\\./(?!kit/|\\.\\./)[^/]+/",
              message: "A widget never imports another widget: move what they share to src/widgets/kit.",
            },
          ],
        },
      ],
    },
  },
  {
    files: ["src/lms/**/*.ts"],
    rules: {
      "no-restricted-imports": [
        "error",
        {
          patterns: [
            {
              regex: "/(shell|widgets)(/|$)",
              message: "lms sits beside the shell, above core: it imports core, never the shell.",
            },
          ],
        },
      ],
    },
  },
  { files: ["**/*.js", "**/*.mjs"], extends: [tseslint.configs.disableTypeChecked] },
);
