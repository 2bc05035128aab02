/**
 * The SCORM 1.2 package of the built site: `imsmanifest.xml` and the ADL/IMS schema files at the root
 * of a zip, next to the site. One SCO, the whole site: the lecture and every exercise run in one page
 * (hash routes), so one launch gives the student everything, and the LMS gets one score for the
 * exercise set (percent solved), one completion, and an interaction per answered part.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { zipSync, type Zippable } from 'fflate';
import { listFiles } from '../../build/offline-precache.ts';

/** The schema files shipped inside every package (as ADL ships them), and validated against. */
export const SCHEMA_DIR = join(dirname(fileURLToPath(import.meta.url)), 'schemas');
export const SCHEMA_FILES = ['imscp_rootv1p1p2.xsd', 'adlcp_rootv1p2.xsd', 'imsmd_rootv1p2p1.xsd', 'ims_xml.xsd'] as const;

/** What the manifest says about the course. */
export interface ManifestInfo {
  readonly identifier: string;
  readonly version: string;
  readonly title: string;
  readonly itemTitle: string;
  /** The site's files, relative to the package root; index.html is the SCO's launch page. */
  readonly files: readonly string[];
}

const xml = (text: string) => text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** The SCORM 1.2 `imsmanifest.xml` for one SCO that launches `index.html`. */
export function scorm12Manifest(info: ManifestInfo): string {
  const files = info.files.map((f) => `      <file href="${xml(encodeURI(f))}"/>`).join('\n');
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${xml(info.identifier)}" version="${xml(info.version)}"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="course">
    <organization identifier="course">
      <title>${xml(info.title)}</title>
      <item identifier="lecture-and-exercises" identifierref="site" isvisible="true">
        <title>${xml(info.itemTitle)}</title>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="site" type="webcontent" adlcp:scormtype="sco" href="index.html">
${files}
    </resource>
  </resources>
</manifest>
`;
}

/** The package's files: the built site at `siteDir`, the manifest and the schemas. */
export function packageFiles(siteDir: string, info: Omit<ManifestInfo, 'files'>): Map<string, Uint8Array> {
  const site = listFiles(siteDir).filter((f) => !f.endsWith('.map'));
  if (!site.includes('index.html')) throw new Error(`${siteDir} has no index.html: build the site first`);
  const files = new Map<string, Uint8Array>();
  for (const f of site) files.set(f, readFileSync(join(siteDir, f)));
  files.set('imsmanifest.xml', new TextEncoder().encode(scorm12Manifest({ ...info, files: site })));
  for (const schema of SCHEMA_FILES) files.set(schema, readFileSync(join(SCHEMA_DIR, schema)));
  return files;
}

/** A zip of `files` (fflate: no `zip` binary needed), with a fixed date so the same site gives the same bytes. */
export function zipPackage(files: ReadonlyMap<string, Uint8Array>): Uint8Array {
  const entries: Zippable = {};
  for (const [path, data] of files) entries[path] = [data, { mtime: new Date('2000-01-01T00:00:00Z') }];
  return zipSync(entries, { level: 9 });
}

/**
 * Validates `manifestPath` against the SCORM 1.2 schemas with `xmllint --schema` (libxml2). The three
 * namespaces of a manifest are pulled in by one small driver schema that imports the shipped files.
 * Returns xmllint's output; throws with it when the manifest is invalid or xmllint is missing.
 */
export function validateManifest(manifestPath: string): string {
  const driver = `<?xml version="1.0"?>
<xsd:schema xmlns:xsd="http://www.w3.org/2001/XMLSchema" targetNamespace="urn:rotations:scorm12-driver">
  <xsd:import namespace="http://www.imsproject.org/xsd/imscp_rootv1p1p2" schemaLocation="${join(SCHEMA_DIR, 'imscp_rootv1p1p2.xsd')}"/>
  <xsd:import namespace="http://www.adlnet.org/xsd/adlcp_rootv1p2" schemaLocation="${join(SCHEMA_DIR, 'adlcp_rootv1p2.xsd')}"/>
  <xsd:import namespace="http://www.imsglobal.org/xsd/imsmd_rootv1p2p1" schemaLocation="${join(SCHEMA_DIR, 'imsmd_rootv1p2p1.xsd')}"/>
</xsd:schema>
`;
  const dir = mkdtempSync(join(tmpdir(), 'scorm-schema-'));
  const driverPath = join(dir, 'scorm12-driver.xsd');
  writeFileSync(driverPath, driver);
  const result = spawnSync('xmllint', ['--noout', '--nonet', '--schema', driverPath, manifestPath], { encoding: 'utf8' });
  rmSync(dir, { recursive: true, force: true });
  if (result.error) throw new Error(`xmllint could not run (${result.error.message}); install it: apt-get install -y libxml2-utils`);
  const output = `${result.stdout}${result.stderr}`.trim();
  if (result.status !== 0) throw new Error(`imsmanifest.xml does not validate against the SCORM 1.2 schemas:\n${output}`);
  return output;
}
