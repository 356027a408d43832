// What the page shows, published on window.__tpViewer for the end-to-end test and for anyone
// scripting the viewer; never read by the page itself.
declare global {
  interface Window {
    __tpViewer: Record<string, unknown>;
  }
}

export function publish(fields: Record<string, unknown>) {
  window.__tpViewer = { ...(window.__tpViewer ?? {}), ...fields };
}

export function resetState() {
  window.__tpViewer = { ready: false };
}
