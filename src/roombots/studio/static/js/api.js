// The studio's JSON API. Every error answer is {"error": "ONE LINE"}; api() throws it as an
// Error whose message is that line.

export async function api(path, body) {
  const init = body === undefined ? {} : {
    method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body),
  };
  const res = await fetch(path, init);
  const type = res.headers.get("content-type") || "";
  const data = type.includes("json") ? await res.json() : await res.text();
  if (!res.ok) {
    const err = new Error(data && data.error ? data.error : `HTTP ${res.status}`);
    err.status = res.status;
    throw err;
  }
  return data;
}

export function download(name, blob) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}

export function goalYaml(name, cells) {
  const rows = cells.map((c) => `  - [${c[0]}, ${c[1]}, ${c[2]}]`).join("\n");
  return `format: roombots-goal/1\nname: ${name}\n# module-cube cells of 110 mm: x y z, z = 0 on the floor\ncells:\n${rows}\n`;
}

export function goalDocument(name, cells) {
  return { format: "roombots-goal/1", name, cells };
}
