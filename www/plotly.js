// Plotly (3.6 MB) loads after the first numbers are on screen, so that the
// first view does not wait for it; every plot awaits this promise.

let loading = null;

/** Resolves with window.Plotly once loaded (null if it failed to load). */
export function plotly() {
  loading ??= new Promise((resolve) => {
    if (window.Plotly) return resolve(window.Plotly);
    const tag = document.createElement('script');
    // Relative to this module, so that the built site works under any URL
    // prefix (scripts/build-site.sh).
    tag.src = new URL('../vendor/plotly/plotly.min.js', import.meta.url).href;
    tag.onload = () => resolve(window.Plotly);
    tag.onerror = () => resolve(null);
    document.head.append(tag);
  });
  return loading;
}
