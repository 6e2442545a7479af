// Extra downloads shown in the top bar beside "Save TOML" / "Save CSV". The BVH and glTF
// downloads (issue 5, pure writers in crates/cpgwalk-export) belong here: each entry names its
// button and builds its file from the app (for example through a wasm export over
// cpgwalk-export). Empty until those writers are exposed to the browser.

export interface Exporter {
  label: string;
  tip: string;
  file: string;
  type: string;
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  make: (app: any) => string;
}

export const EXPORTERS: Exporter[] = [];
