#!/usr/bin/env node
// The API contract against the scene parser.
//
//   node tests/contract/contract.js --phongd build/phongd [--serve]
//
// 1. api/openapi.json is a valid OpenAPI 3.1 document (swagger-parser), and
//    names every route that http/HttpService.cpp installs.
// 2. The scene's JSON Schema, the standalone form of components.schemas that
//    the server serves at /v1/scene.schema.json, compiles under ajv's draft
//    2020-12 (strict), and accepts every scene in the repository, which the
//    parser (`phongd plan`) accepts too.
// 3. Every scene of cases.json's "valid" list is accepted by both, and every
//    one of its "invalid" list is rejected by the schema and by the
//    parser, each at the JSON Pointers the case names: `pointers` for both,
//    `parserOnly` / `schemaOnly` (with a reason) where only one can see it.
//
// The parser's answer comes from the real binary: `phongd plan -` (one line
// per problem on stderr, exit 2), or with --serve a `phongd serve` started
// here, whose 422s carry errors[].pointer; with --serve the OpenAPI document
// and the schema are also fetched from that server and must equal the
// repository's.
"use strict";

const { spawn } = require("node:child_process");
const fs = require("node:fs");
const path = require("node:path");
const SwaggerParser = require("@apidevtools/swagger-parser");
const { startPhongd } = require("../node/startPhongd");
const Ajv2020 = require("ajv/dist/2020").default;


// Routes documented ahead of http/HttpService.cpp. The check says so, and
// fails once the server installs one: take it off the list then.
const NOT_SERVED_YET = new Set([]);

function parseArguments(argv) {
  const options = { repo: path.resolve(__dirname, "../.."), phongd: null, serve: false };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    if (a === "--phongd") options.phongd = path.resolve(argv[++i]);
    else if (a === "--repo") options.repo = path.resolve(argv[++i]);
    else if (a === "--serve") options.serve = true;
    else throw new Error(`unknown argument ${a}`);
  }
  if (!options.phongd) throw new Error("--phongd PATH is required");
  return options;
}

// The standalone scene schema: components.schemas as $defs, each
// "#/components/schemas/NAME" written "#/$defs/NAME". The server serves
// exactly this at /v1/scene.schema.json.
function sceneSchemaOf(openapi) {
  const defs = JSON.parse(
    JSON.stringify(openapi.components.schemas).split('"#/components/schemas/').join('"#/$defs/'));
  return {
    $schema: "https://json-schema.org/draft/2020-12/schema",
    title: "phongd scene",
    $ref: "#/$defs/Scene",
    $defs: defs,
  };
}

// JSON text with every object's members in key order: the server (nlohmann)
// writes them sorted, JSON.parse keeps the order they came in.
function canonical(value) {
  if (Array.isArray(value)) return `[${value.map(canonical).join(",")}]`;
  if (value && typeof value === "object") {
    return `{${Object.keys(value).sort().map((k) => `${JSON.stringify(k)}:${canonical(value[k])}`).join(",")}}`;
  }
  return JSON.stringify(value);
}

function escapeToken(token) {
  return String(token).replace(/~/g, "~0").replace(/\//g, "~1");
}

// Where ajv's errors point: instancePath, plus the property for `required`
// and `additionalProperties`. The combinators' own errors ("must match then
// schema", "must match a schema in anyOf") stand for errors of their branches,
// which are kept, so they are left out.
function schemaPointers(errors) {
  const pointers = new Set();
  for (const e of errors || []) {
    if (e.keyword === "if" || e.keyword === "anyOf" || e.keyword === "oneOf") continue;
    if (e.keyword === "required") pointers.add(`${e.instancePath}/${escapeToken(e.params.missingProperty)}`);
    else if (e.keyword === "additionalProperties") {
      pointers.add(`${e.instancePath}/${escapeToken(e.params.additionalProperty)}`);
    } else pointers.add(e.instancePath);
  }
  return pointers;
}

function run(command, args, input) {
  return new Promise((resolve, reject) => {
    const child = spawn(command, args, { stdio: ["pipe", "pipe", "pipe"] });
    let stdout = "";
    let stderr = "";
    child.stdout.on("data", (d) => (stdout += d));
    child.stderr.on("data", (d) => (stderr += d));
    child.on("error", reject);
    child.on("close", (code) => resolve({ code, stdout, stderr }));
    child.stdin.end(input);
  });
}

// `phongd plan -` prints a problem as "phongd: -: /objects/0/radius: must be > 0"
// (or without the "phongd: " prefix); "/" alone is the whole document.
function pointerOfLine(line) {
  const match = /(?:^|: )(\/[^\s]*): /.exec(line);
  if (!match) return null;
  return match[1] === "/" ? "" : match[1];
}

async function parserViaCli(phongd, text) {
  const { code, stderr } = await run(phongd, ["plan", "-"], text);
  const pointers = new Set();
  for (const line of stderr.split("\n")) {
    const p = pointerOfLine(line);
    if (p !== null) pointers.add(p);
  }
  return { accepted: code === 0, pointers, raw: `exit ${code}: ${stderr.trim()}` };
}

class Server {
  static async start(phongd) {
    const started = await startPhongd(phongd, ["--workers", "1", "--reference-threads", "1"]);
    const server = new Server();
    server.child = started.child;
    server.base = started.base;
    return server;
  }

  async json(route) {
    const answer = await fetch(this.base + route);
    if (answer.status !== 200) throw new Error(`GET ${route}: ${answer.status}`);
    return answer.json();
  }

  async parse(text) {
    const answer = await fetch(this.base + "/v1/render", {
      method: "POST", headers: { "Content-Type": "application/json" }, body: text });
    const body = Buffer.from(await answer.arrayBuffer());
    const pointers = new Set();
    if (answer.status === 422) {
      for (const e of JSON.parse(body.toString()).errors || []) pointers.add(e.pointer);
    }
    return { accepted: answer.status === 200, pointers, raw: `HTTP ${answer.status}: ${body.toString().slice(0, 400)}` };
  }

  stop() {
    this.child.kill("SIGTERM");
  }
}

// At most `limit` of the promises made by `tasks` at once, in order.
async function inTurn(tasks, limit) {
  const results = new Array(tasks.length);
  let next = 0;
  const worker = async () => {
    while (next < tasks.length) {
      const i = next++;
      results[i] = await tasks[i]();
    }
  };
  await Promise.all(Array.from({ length: Math.min(limit, tasks.length) }, worker));
  return results;
}

function sorted(set) {
  return [...set].sort();
}

function sameSet(a, b) {
  return a.size === b.size && [...a].every((x) => b.has(x));
}

function validScenes(repo) {
  const files = [];
  for (const dir of ["tests/golden", "tests/budget", "tests/stability", "docs/scenes"]) {
    const full = path.join(repo, dir);
    if (!fs.existsSync(full)) continue;
    for (const name of fs.readdirSync(full).sort()) {
      // tests/stability/catalogue.json lists the scenes beside it; it is not one.
      if (name.endsWith(".json") && name !== "catalogue.json") files.push(path.join(dir, name));
    }
  }
  files.push("docs/textbook-sphere.json");
  return files;
}

// The routes of http/Routes.cpp's table, as string literals, and the
// playground's, as http/Playground.h lists them in kPlaygroundRoutes (the
// methods of each are RouteTableTest's to check).
function serverRoutes(repo) {
  const source = fs.readFileSync(path.join(repo, "http/Routes.cpp"), "utf8");
  // The /v1/ routes, and /metrics where Prometheus looks for it.
  const routes = [...source.matchAll(/"(\/v1\/[A-Za-z0-9_.\/-]+|\/metrics)"/g)].map((m) => m[1]);
  const playground = fs.readFileSync(path.join(repo, "http/Playground.h"), "utf8");
  const list = /kPlaygroundRoutes\[\]\s*=\s*\{(.*)\};/.exec(playground);
  if (list) routes.push(...[...list[1].matchAll(/"([^"]*)"/g)].map((m) => m[1]));
  return new Set(routes);
}

async function main() {
  const options = parseArguments(process.argv.slice(2));
  const failures = [];
  let checks = 0;
  const check = (ok, what) => {
    ++checks;
    if (!ok) failures.push(what);
    return ok;
  };

  // 1. The OpenAPI document.
  const openapiPath = path.join(options.repo, "api/openapi.json");
  const openapi = JSON.parse(fs.readFileSync(openapiPath, "utf8"));
  try {
    await SwaggerParser.validate(structuredClone(openapi));
    check(true, "");
  } catch (error) {
    check(false, `api/openapi.json is not a valid OpenAPI document: ${error.message}`);
  }
  check(openapi.openapi === "3.1.0", `openapi is ${openapi.openapi}, not 3.1.0`);
  const documented = new Set(Object.keys(openapi.paths));
  const installed = serverRoutes(options.repo);
  for (const route of installed) check(documented.has(route), `${route} is served but not in api/openapi.json`);
  for (const route of documented) {
    if (NOT_SERVED_YET.has(route)) {
      check(!installed.has(route), `${route} is served now: take it off NOT_SERVED_YET in ${path.basename(__filename)}`);
    } else {
      check(installed.has(route), `${route} is in api/openapi.json but not served`);
    }
  }
  for (const [route, item] of Object.entries(openapi.paths)) {
    if (item.get) check(Boolean(item.head), `${route} has GET but no HEAD`);
    check(Boolean(item.options && item.options.responses["204"]), `${route} has no OPTIONS 204 (CORS preflight)`);
  }

  // 2. The schema.
  const schema = sceneSchemaOf(openapi);
  const ajv = new Ajv2020({ allErrors: true, strict: true, strictRequired: false, allowUnionTypes: true });
  const validate = ajv.compile(schema);
  // Each `default` is a value its own schema accepts.
  const withDefaults = [];
  const walk = (node, where) => {
    if (Array.isArray(node)) node.forEach((n, i) => walk(n, `${where}/${i}`));
    else if (node && typeof node === "object") {
      if ("default" in node) withDefaults.push([where, node]);
      for (const [key, value] of Object.entries(node)) if (key !== "default") walk(value, `${where}/${key}`);
    }
  };
  walk(schema.$defs, "#/$defs");
  for (const [where, node] of withDefaults) {
    const { default: value, ...rest } = node;
    const validateDefault = ajv.compile({ $defs: schema.$defs, ...rest });
    check(validateDefault(value), `${where}: its default ${JSON.stringify(value)} is not valid by its own schema`);
  }

  let server = null;
  let parse = (text) => parserViaCli(options.phongd, text);
  if (options.serve) {
    server = await Server.start(options.phongd);
    parse = (text) => server.parse(text);
  }
  try {
    if (server) {
      const servedOpenapi = await server.json("/v1/openapi.json");
      check(canonical(servedOpenapi) === canonical(openapi),
            "/v1/openapi.json differs from api/openapi.json");
      const servedSchema = await server.json("/v1/scene.schema.json");
      check(canonical(servedSchema) === canonical(schema),
            "/v1/scene.schema.json differs from api/openapi.json's components.schemas as $defs");
    }

    const scenes = validScenes(options.repo);
    const validResults = await inTurn(scenes.map((file) => async () => {
      const text = fs.readFileSync(path.join(options.repo, file), "utf8");
      const schemaOk = validate(JSON.parse(text));
      const schemaErrors = schemaOk ? [] : validate.errors.map((e) => `${e.instancePath} ${e.message}`);
      const parsed = await parserViaCli(options.phongd, text);
      return { file, schemaOk, schemaErrors, parsed };
    }), 2);
    let validAccepted = 0;
    for (const r of validResults) {
      const ok = check(r.schemaOk, `${r.file}: the schema refuses it: ${r.schemaErrors.join("; ")}`) &
                 check(r.parsed.accepted, `${r.file}: the parser refuses it: ${r.parsed.raw}`);
      if (ok) ++validAccepted;
    }

    // 3. The invalid corpus.
    const cases = JSON.parse(fs.readFileSync(path.join(__dirname, "cases.json"), "utf8"));
    // Scenes at the edges of the ranges: both must accept them.
    const edgeResults = await inTurn(cases.valid.map((c) => async () => {
      const schemaOk = validate(c.scene);
      const schemaErrors = schemaOk ? [] : validate.errors.map((e) => `${e.instancePath} ${e.message}`);
      const parsed = await parserViaCli(options.phongd, JSON.stringify(c.scene));
      return { c, schemaOk, schemaErrors, parsed };
    }), 2);
    let edgesAccepted = 0;
    for (const r of edgeResults) {
      const ok = check(r.schemaOk, `valid case ${r.c.name}: the schema refuses it: ${r.schemaErrors.join("; ")}`) &
                 check(r.parsed.accepted, `valid case ${r.c.name}: the parser refuses it: ${r.parsed.raw}`);
      if (ok) ++edgesAccepted;
    }

    const corpus = cases.invalid;
    const names = new Set();
    const results = await inTurn(corpus.map((c) => async () => {
      const text = JSON.stringify(c.scene);
      const schemaOk = validate(c.scene);
      const fromSchema = schemaOk ? new Set() : schemaPointers(validate.errors);
      const schemaSaid = schemaOk ? "" : validate.errors.map((e) => `${e.instancePath} ${e.message}`).join("; ");
      const fromParser = await parse(text);
      return { c, schemaOk, fromSchema, schemaSaid, fromParser };
    }), 2);
    let schemaRejected = 0;
    let parserRejected = 0;
    let agreeing = 0;
    let agreeingPointers = 0;
    let parserOnly = 0;
    let schemaOnly = 0;
    for (const { c, schemaOk, fromSchema, schemaSaid, fromParser } of results) {
      const where = `invalid case ${c.name}`;
      check(!names.has(c.name), `${where}: the name is used twice`);
      names.add(c.name);
      for (const side of ["parserOnly", "schemaOnly"]) {
        if (c[side]) {
          check(typeof c[side].why === "string" && c[side].why.length > 0, `${where}: ${side} gives no reason`);
          check(c[side].pointers.length > 0, `${where}: ${side} names no pointer`);
        }
      }
      const both = new Set(c.pointers);
      const expectSchema = new Set([...both, ...((c.schemaOnly && c.schemaOnly.pointers) || [])]);
      const expectParser = new Set([...both, ...((c.parserOnly && c.parserOnly.pointers) || [])]);
      check(expectSchema.size > 0 || expectParser.size > 0, `${where}: names no pointer at all`);
      if (c.parserOnly) ++parserOnly;
      if (c.schemaOnly) ++schemaOnly;

      const schemaFine = check(schemaOk === (expectSchema.size === 0) && sameSet(fromSchema, expectSchema),
        `${where}: the schema ${schemaOk ? "accepts it" : `points at [${sorted(fromSchema)}]`}, ` +
        `expected ${expectSchema.size === 0 ? "acceptance" : `[${sorted(expectSchema)}]`}` +
        (schemaOk ? "" : ` (${schemaSaid})`));
      const parserFine = check(fromParser.accepted === (expectParser.size === 0) &&
                               sameSet(fromParser.pointers, expectParser),
        `${where}: the parser ${fromParser.accepted ? "accepts it" : `points at [${sorted(fromParser.pointers)}]`}, ` +
        `expected ${expectParser.size === 0 ? "acceptance" : `[${sorted(expectParser)}]`} (${fromParser.raw})`);
      if (!schemaOk) ++schemaRejected;
      if (!fromParser.accepted) ++parserRejected;
      if (schemaFine && parserFine) {
        ++agreeing;
        agreeingPointers += both.size;
      }
    }

    const via = server ? "POST /v1/render" : "phongd plan";
    console.log(`contract: api/openapi.json is valid OpenAPI ${openapi.openapi}; ${documented.size} routes, ` +
                `${Object.keys(openapi.components.schemas).length} schemas, ${withDefaults.length} defaults valid by their own schema`);
    if (NOT_SERVED_YET.size > 0) {
      console.log(`contract: documented, not yet in http/Routes.cpp: ${[...NOT_SERVED_YET].join(", ")}`);
    }
    console.log(`contract: valid scenes accepted by the schema and the parser: ${validAccepted} of ${scenes.length} ` +
                `in the repository, ${edgesAccepted} of ${cases.valid.length} at the edges of the ranges`);
    console.log(`contract: invalid cases rejected: ${schemaRejected} of ${corpus.length} by the schema, ` +
                `${parserRejected} of ${corpus.length} by the parser (${via})`);
    console.log(`contract: cases whose pointers agree with the case: ${agreeing} of ${corpus.length} ` +
                `(${agreeingPointers} pointers reported by both; ${parserOnly} cases the parser alone can see, ` +
                `${schemaOnly} the schema alone)`);
  } finally {
    if (server) server.stop();
  }

  for (const f of failures) console.log(`FAILED: ${f}`);
  console.log(`${checks - failures.length} passed, ${failures.length} failed`);
  process.exitCode = failures.length === 0 ? 0 : 1;
}

main().catch((error) => {
  console.error(error.stack || String(error));
  process.exitCode = 1;
});
