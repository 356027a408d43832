// Where the page reads a run's or a benchmark's files from: the `tplan view` server, or the
// <script> elements `tplan export-html` inlined into the page (docs/viewer.md).

export interface Listing {
  format: string;
  format_version: number;
  kind: 'run' | 'bench';
  name: string;
  files: string[];
}

export interface DataSource {
  readonly listing: Listing;
  readonly offline: boolean;
  has(path: string): boolean;
  text(path: string): Promise<string>;
  bytes(path: string): Promise<ArrayBuffer>;
}

export const SUPPORTED_FORMAT_VERSION = 1;

function checkListing(l: Listing): Listing {
  if (l.format !== 'terrainplanner-view') throw new Error(`not a TerrainPlanner listing: ${l.format}`);
  if (l.format_version > SUPPORTED_FORMAT_VERSION)
    throw new Error(`view format ${l.format_version} is newer than this viewer (${SUPPORTED_FORMAT_VERSION})`);
  return l;
}

class ServerSource implements DataSource {
  readonly offline = false;
  private readonly files: Set<string>;
  constructor(readonly listing: Listing) {
    this.files = new Set(listing.files);
  }
  has(path: string) {
    return this.files.has(path);
  }
  private async get(path: string): Promise<Response> {
    const url = 'data/' + path.split('/').map(encodeURIComponent).join('/');
    const r = await fetch(url, { cache: 'no-store' });
    if (!r.ok) throw new Error(`${path}: HTTP ${r.status}`);
    return r;
  }
  async text(path: string) {
    return (await this.get(path)).text();
  }
  async bytes(path: string) {
    return (await this.get(path)).arrayBuffer();
  }
}

export function base64ToBytes(text: string): Uint8Array {
  const binary = atob(text);
  const out = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) out[i] = binary.charCodeAt(i);
  return out;
}

async function gunzip(bytes: Uint8Array): Promise<ArrayBuffer> {
  const stream = new Blob([bytes as BlobPart]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Response(stream).arrayBuffer();
}

class InlineSource implements DataSource {
  readonly offline = true;
  private readonly elements = new Map<string, HTMLScriptElement>();
  constructor(readonly listing: Listing) {
    document.querySelectorAll<HTMLScriptElement>('script[data-tp-file]').forEach((e) => {
      this.elements.set(e.dataset.tpFile!, e);
    });
  }
  has(path: string) {
    return this.elements.has(path);
  }
  async bytes(path: string): Promise<ArrayBuffer> {
    const e = this.elements.get(path);
    if (!e) throw new Error(`${path}: not in this page`);
    const raw = base64ToBytes(e.textContent ?? '');
    if (e.dataset.encoding === 'gzip+base64') return gunzip(raw);
    return raw.buffer as ArrayBuffer;
  }
  async text(path: string) {
    return new TextDecoder().decode(await this.bytes(path));
  }
}

export async function openSource(): Promise<DataSource> {
  const inline = document.getElementById('tp-listing');
  if (inline) return new InlineSource(checkListing(JSON.parse(inline.textContent ?? '{}')));
  const r = await fetch('api/listing', { cache: 'no-store' });
  if (!r.ok) throw new Error(`api/listing: HTTP ${r.status}`);
  return new ServerSource(checkListing(await r.json()));
}

// Joins a directory prefix ('' or 'runs/x') and a relative path, resolving '..'.
export function joinPath(dir: string, relative: string): string {
  const parts = dir ? dir.split('/') : [];
  for (const p of relative.split('/')) {
    if (p === '..') parts.pop();
    else if (p !== '.' && p !== '') parts.push(p);
  }
  return parts.join('/');
}
