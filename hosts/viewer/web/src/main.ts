// The TerrainPlanner replay viewer: one page for a run or a benchmark (docs/viewer.md).
// Routes: #/ the directory itself; #/run/<dir> a run below it (a benchmark's trial).
import './style.css';
import { showBench } from './bench/benchView';
import { DataSource, openSource } from './data/source';
import { showRun } from './run/runView';
import { h } from './ui/dom';
import { publish, resetState } from './ui/testState';

async function route(source: DataSource, app: HTMLElement) {
  resetState();
  const hash = decodeURIComponent(location.hash.replace(/^#\/?/, ''));
  const crumbs = document.getElementById('crumbs')!;
  crumbs.textContent = ` / ${source.listing.kind} ${source.listing.name}${source.offline ? ' (offline copy)' : ''}`;
  try {
    if (hash.startsWith('run/')) {
      const dir = hash.slice(4).replace(/\/$/, '');
      document.title = `${dir} · TerrainPlanner`;
      await showRun(app, source, dir, source.listing.kind === 'bench');
    } else if (source.listing.kind === 'bench') {
      document.title = `${source.listing.name} · TerrainPlanner benchmark`;
      await showBench(app, source, (id) => (location.hash = `#/run/runs/${encodeURIComponent(id)}`));
    } else {
      document.title = `${source.listing.name} · TerrainPlanner run`;
      await showRun(app, source, '', false);
    }
  } catch (e) {
    console.error(e);
    app.replaceChildren(h('p', { class: 'error', 'data-testid': 'error' }, `Cannot show this: ${(e as Error).message}`));
    publish({ error: String((e as Error).message), ready: true });
  }
}

async function main() {
  const app = document.getElementById('app')!;
  let source: DataSource;
  try {
    source = await openSource();
  } catch (e) {
    app.replaceChildren(h('p', { class: 'error', 'data-testid': 'error' }, `No data: ${(e as Error).message}`));
    publish({ error: String((e as Error).message), ready: true });
    return;
  }
  window.addEventListener('hashchange', () => route(source, app));
  await route(source, app);
}

main();
