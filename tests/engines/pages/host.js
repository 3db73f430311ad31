// What an LMS page does with embed.html's height messages (README, "Embedding").
addEventListener("message", (e) => {
  if (e.source !== document.getElementById("figure").contentWindow || e.data?.type !== "washing-machine-sim:resize") return;
  document.getElementById("figure").style.height = `${e.data.height}px`;
  window.lastHeight = e.data.height;
});
