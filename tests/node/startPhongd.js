// Starts `phongd serve` on a free loopback port for a node test, and says
// where it listens once its log says so.
"use strict";

const { spawn } = require("node:child_process");

// Resolves {child, base, log()} once phongd logs "listening"; rejects when it
// exits first or does not listen within a minute.
function startPhongd(phongd, extraArguments = []) {
  const child = spawn(phongd, ["serve", "--host", "127.0.0.1", "--port", "0", ...extraArguments],
                      { stdio: ["ignore", "ignore", "pipe"] });
  let log = "";
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`phongd serve did not start listening:\n${log}`)), 60000);
    child.stderr.on("data", (d) => {
      log += d;
      const match = /"msg":"listening".*"port":([0-9]+)/.exec(log);
      if (match) {
        clearTimeout(timer);
        resolve({ child, base: `http://127.0.0.1:${match[1]}`, log: () => log });
      }
    });
    child.on("exit", (code) => reject(new Error(`phongd serve exited ${code}:\n${log}`)));
  });
}

module.exports = { startPhongd };
