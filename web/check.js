// Before the app loads: say plainly what is missing instead of leaving a
// blank canvas. The app itself reports a failure to create its surface.
(function () {
  function fail(text) {
    var error = document.getElementById("ringwing_error");
    var loading = document.getElementById("ringwing_loading");
    if (loading) loading.hidden = true;
    if (error) {
      error.textContent = text;
      error.hidden = false;
    }
  }
  if (typeof WebAssembly !== "object") {
    fail("ringwing needs WebAssembly, which this browser does not offer.");
    return;
  }
  var probe = document.createElement("canvas");
  if (!navigator.gpu && !probe.getContext("webgl2")) {
    fail("ringwing needs WebGL2 or WebGPU, which this browser does not offer (or has turned off).");
  }
})();
