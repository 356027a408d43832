// The layers a run's view offers: those the manifest lists and the ones derived from them here
// (the mosaic against the prior, the soil cost's UCB against its mean), each loaded once.
import { DataSource, joinPath } from '../data/source';
import { LayerEntry, Manifest, Raster } from '../data/viewFormat';
import { FloatField, styleDifference, styleFloat, styleLabels, styleOccupancy, styleRelief, Styled } from './rasterStyle';

export interface LayerChoice {
  id: string;
  group: string;
  title: string;
  unit: string;
  needs: string[]; // manifest layer ids
}

export const GROUPS: Record<string, string> = {
  truth: 'Truth (what the judge sees)',
  prior: 'Prior (what the planner started from)',
  belief: 'Belief (mapped, at the end of the run)',
  derived: 'Comparisons',
};

const DERIVED: LayerChoice[] = [
  { id: 'derived/mosaic-prior', group: 'derived', title: 'mosaic − prior elevation', unit: 'm', needs: ['belief/elevation', 'prior/elevation'] },
  { id: 'derived/ucb-mean', group: 'derived', title: 'soil cost UCB − mean', unit: '1', needs: ['belief/c_soil_ucb', 'belief/c_soil'] },
];

export class LayerCatalog {
  readonly choices: LayerChoice[];
  private readonly entries = new Map<string, LayerEntry>();
  private readonly rasters = new Map<string, Promise<Raster>>();
  private readonly styled = new Map<string, Styled>();
  readonly loaded = new Map<string, Raster>();

  constructor(
    private readonly source: DataSource,
    private readonly viewDir: string,
    readonly manifest: Manifest,
  ) {
    for (const e of manifest.layers) this.entries.set(e.id, e);
    this.choices = manifest.layers.map((e) => ({
      id: e.id,
      group: e.source,
      title: e.name,
      unit: e.unit,
      needs: [e.id],
    }));
    for (const d of DERIVED) if (d.needs.every((n) => this.entries.has(n))) this.choices.push(d);
  }

  entry(id: string) {
    return this.entries.get(id);
  }

  raster(id: string): Promise<Raster> {
    let p = this.rasters.get(id);
    if (!p) {
      const e = this.entries.get(id);
      if (!e) return Promise.reject(new Error(`no layer ${id}`));
      p = this.source.bytes(joinPath(this.viewDir, e.file)).then((b) => {
        const r = new Raster(e, b);
        this.loaded.set(id, r);
        return r;
      });
      this.rasters.set(id, p);
    }
    return p;
  }

  // Every layer, a few at a time, for the cell readout.
  async loadAll(onEach: () => void) {
    const ids = this.manifest.layers.map((e) => e.id);
    const workers = Array.from({ length: 4 }, async () => {
      for (let id = ids.shift(); id !== undefined; id = ids.shift()) {
        await this.raster(id);
        onEach();
      }
    });
    await Promise.all(workers);
  }

  async style(id: string): Promise<Styled> {
    const cached = this.styled.get(id);
    if (cached) return cached;
    const choice = this.choices.find((c) => c.id === id);
    if (!choice) throw new Error(`no layer ${id}`);
    const rasters = await Promise.all(choice.needs.map((n) => this.raster(n)));
    const res = this.manifest.stored_grid.resolution;
    let s: Styled;
    if (id === 'derived/mosaic-prior') s = styleDifference(difference(rasters[0], rasters[1]), choice.title, 'm');
    else if (id === 'derived/ucb-mean') s = styleDifference(difference(rasters[0], rasters[1]), choice.title, '1');
    else {
      const r = rasters[0];
      if (r.entry.kind === 'label') s = styleLabels(r);
      else if (r.entry.name === 'occupancy') s = styleOccupancy(r);
      else if (r.entry.name === 'elevation') s = styleRelief(field(r), res, `${r.entry.source} elevation`);
      else s = styleFloat(r);
    }
    this.styled.set(id, s);
    return s;
  }
}

function field(r: Raster): FloatField {
  return { nx: r.nx, ny: r.ny, values: r.values() };
}

function difference(a: Raster, b: Raster): FloatField {
  const va = a.values(),
    vb = b.values();
  const out = new Float32Array(va.length);
  for (let i = 0; i < out.length; ++i) out[i] = va[i] - vb[i];
  return { nx: a.nx, ny: a.ny, values: out };
}
