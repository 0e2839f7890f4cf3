// trunk's initializer (index.html, data-initializer): while the wasm downloads, the loading
// line says how much has arrived ("Loading QMS… 2.1 MB received"), then "Starting QMS…"
// until the app's first frame removes it (src/web.rs). No total is shown: the size trunk
// hands over is the wasm's before wasm-opt (8.2 MB for 6.9 MB sent), and a compressed
// response's length is not the bytes that arrive. At the end trunk reports its size as
// arrived; that report is left out. What it showed is kept in window.qmsLoading for the
// browser tests.
export default function initializer() {
  const line = () => document.getElementById("qms_loading");
  const mb = (bytes) => (bytes / 1e6).toFixed(1);
  const state = { events: 0, received: 0, texts: [] };
  window.qmsLoading = state;
  const show = (text) => {
    const el = line();
    if (el) el.textContent = text;
    if (state.texts[state.texts.length - 1] !== text) state.texts.push(text);
  };
  return {
    onStart: () => show("Loading QMS…"),
    onProgress: ({ current, total }) => {
      if (current === total && state.received > 0) return; // trunk's end-of-stream report
      state.events += 1;
      state.received = current;
      show(`Loading QMS… ${mb(current)} MB received`);
    },
    onComplete: () => show("Starting QMS…"),
    onSuccess: () => {},
    onFailure: (error) => show(`QMS could not load: ${error}`),
  };
}
