// The API reference, rendered from /v1/openapi.json (no external scripts).
"use strict";
// el() comes from dom.js.

function resolve(spec, s) {
  if (s && s.$ref) return spec.components.schemas[s.$ref.split("/").pop()];
  return s || {};
}

function typeOf(spec, s) {
  s = resolve(spec, s);
  if (s.anyOf) return s.anyOf.map((x) => typeOf(spec, x)).join(" | ");
  if (s.type === "array") return `${typeOf(spec, s.items)}[]`;
  if (s.enum) return s.enum.map((x) => JSON.stringify(x)).join(" | ");
  return s.type || (s.$ref ? s.$ref.split("/").pop() : "any");
}

function schemaTable(spec, schema) {
  const s = resolve(spec, schema);
  const t = el("table", { class: "signs" });
  t.append(el("tr", {}, el("th", { text: "field" }), el("th", { text: "type" }),
              el("th", { text: "default" }), el("th", { text: "" })));
  for (const [name, p] of Object.entries(s.properties || {})) {
    const req = (s.required || []).includes(name);
    t.append(el("tr", {}, el("td", { text: name + (req ? " *" : "") }),
                el("td", { text: typeOf(spec, p) }),
                el("td", { text: p.default === undefined ? "" : JSON.stringify(p.default) }),
                el("td", { text: p.description || "" })));
  }
  return t;
}

async function start() {
  const spec = await (await fetch("/v1/openapi.json")).json();
  document.getElementById("version").textContent = `pgagen ${spec.info.version}`;
  const doc = document.getElementById("doc");
  doc.textContent = "";
  doc.append(el("p", { text: spec.info.description }));
  for (const [path, ops] of Object.entries(spec.paths)) {
    for (const [method, op] of Object.entries(ops)) {
      const box = el("section", { class: "box endpoint", id: `${method}-${path}` });
      box.append(el("h2", {}, el("code", { text: `${method.toUpperCase()} ${path}` })));
      if (op.description) box.append(el("p", { text: op.description }));
      const params = op.parameters || [];
      if (params.length) {
        const t = el("table", { class: "signs" });
        t.append(el("tr", {}, el("th", { text: "query" }), el("th", { text: "type" }),
                    el("th", { text: "default" })));
        for (const p of params)
          t.append(el("tr", {}, el("td", { text: p.name + (p.required ? " *" : "") }),
                      el("td", { text: typeOf(spec, p.schema) }),
                      el("td", { text: p.schema && p.schema.default !== undefined
                                 ? JSON.stringify(p.schema.default) : "" })));
        box.append(t);
      }
      const body = op.requestBody && op.requestBody.content;
      if (body) {
        for (const [type, c] of Object.entries(body)) {
          box.append(el("p", {}, el("b", { text: "body " }), el("code", { text: type })));
          if (c.schema && (c.schema.$ref || c.schema.properties)) {
            box.append(schemaTable(spec, c.schema));
            const ex = resolve(spec, c.schema).examples;
            if (ex && ex.length) box.append(el("pre", { text: JSON.stringify(ex[0]) }));
          }
        }
      }
      doc.append(box);
    }
  }
  document.body.dataset.state = "ok";
}

start();
