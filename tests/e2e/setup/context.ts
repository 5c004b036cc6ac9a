// What the global setup hands to every test file through provide/inject.
declare module "vitest" {
  export interface ProvidedContext {
    /** The built site's root, ending with "/", served under a nested sub-path. */
    baseURL: string;
    /** The Chromium executable the tests drive. */
    chromePath: string;
    /** Absolute path of the built site. */
    distDir: string;
    /** Every built page, relative to distDir, with "/" separators: "index.html", "lessons/…". */
    pages: string[];
  }
}

export {};
