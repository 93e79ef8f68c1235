// Browser-safe helpers of the benches that run in Node and in Chromium alike.

/** Yield to the event loop without setTimeout's clamping, so queued messages (a worker's) are handled. */
export function eventLoopYielder(): () => Promise<void> {
  const channel = new MessageChannel();
  return () =>
    new Promise<void>((resolve) => {
      channel.port1.onmessage = () => resolve();
      channel.port2.postMessage(null);
    });
}
