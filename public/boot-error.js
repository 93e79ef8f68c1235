// A classic script of its own, run before the page's module: if the page's code cannot load (a missing chunk, a
// stopped server), it says so instead of showing the loading screen for ever. It is a file, not an inline
// script, so the Content-Security-Policy can forbid inline code (docs/hosting.md).
window.addEventListener(
  'error',
  (e) => {
    if (!(e.target instanceof HTMLScriptElement)) return;
    const box = document.getElementById('error');
    const loading = document.getElementById('loading');
    if (!box || !loading) return;
    const src = e.target.src;
    box.textContent =
      `The virtual human could not start: its code failed to load (${src}). Is the server (npm start) running?\n\n` +
      `バーチャルヒューマンを起動できませんでした。プログラム（${src}）を読み込めません。サーバー（npm start）は動いていますか？`;
    box.hidden = false;
    loading.hidden = true;
  },
  true,
);
