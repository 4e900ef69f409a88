import { createReadStream, existsSync } from "node:fs";
import { extname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { mkdir, open, readdir, rename, rm, stat } from "node:fs/promises";
import { createServer } from "node:http";
import { createHash, randomBytes, timingSafeEqual } from "node:crypto";
import Database from "better-sqlite3";
// web/server/config.ts
/**
* The share server's settings, their defaults, and `npm run serve -- …` option parsing.
* Sizes accept the suffixes K, M, G (binary: ×1024, so 256M = 256 MiB).
*/
var MiB = 1048576;
var DEFAULT_LIMITS = {
	maxSceneBytes: 256 * MiB,
	maxDocumentBytes: 1 * MiB,
	publish: {
		burst: 60,
		perHour: 120
	},
	upload: {
		burst: 60,
		perHour: 120
	},
	read: {
		burst: 600,
		perHour: 36e3
	}
};
var DEFAULT_PORT = 8080;
var DEFAULT_HOST = "127.0.0.1";
function defaultConfig(root) {
	return {
		dataDir: resolve(root, "data"),
		host: DEFAULT_HOST,
		port: DEFAULT_PORT,
		staticDir: resolve(root, "dist"),
		limits: { ...DEFAULT_LIMITS },
		sceneGraceMs: 36e5,
		collectEveryMs: 6e5,
		trustProxy: false
	};
}
var USAGE = `Usage: npm run serve -- [options]

Builds the editor and serves it together with the share API (Publish) on one port.

Options:
  --data DIR            where shots and scenes are stored (default ./data)
  --port N              TCP port (default ${DEFAULT_PORT}; 0 picks a free one)
  --host ADDRESS        interface to listen on (default ${DEFAULT_HOST}; 0.0.0.0 for a team)
  --max-upload SIZE     largest scene file accepted (default 256M; K, M, G suffixes)
  --max-document SIZE   largest camera document accepted (default 1M)
  --publish-limit N     publishes per client and hour, after a burst of 60 (default 120)
  --trust-proxy         take client addresses from X-Forwarded-For (behind your own proxy)
  --help                this text`;
var SIZE_UNITS = {
	"": 1,
	b: 1,
	k: 1024,
	kb: 1024,
	kib: 1024,
	m: MiB,
	mb: MiB,
	mib: MiB,
	g: 1024 * MiB,
	gb: 1024 * MiB,
	gib: 1024 * MiB
};
/** "256M" → 268435456; undefined when not a size. */
function parseSize(text) {
	const match = /^(\d+(?:\.\d+)?)\s*([a-z]*)$/i.exec(text.trim());
	const unit = match ? SIZE_UNITS[match[2].toLowerCase()] : void 0;
	if (!match || unit === void 0) return void 0;
	const bytes = Math.floor(Number(match[1]) * unit);
	return bytes > 0 && Number.isSafeInteger(bytes) ? bytes : void 0;
}
/** Reads the command line over the defaults for a checkout at `root`. Paths resolve against `cwd`. */
function parseServeArgs(argv, root, cwd) {
	const config = defaultConfig(root);
	config.dataDir = resolve(cwd, "data");
	const limits = config.limits;
	for (let i = 0; i < argv.length; i++) {
		const flag = argv[i];
		if (flag === "--help" || flag === "-h") return { kind: "help" };
		if (flag === "--trust-proxy") {
			config.trustProxy = true;
			continue;
		}
		const value = argv[i + 1];
		if (![
			"--data",
			"--port",
			"--host",
			"--max-upload",
			"--max-document",
			"--publish-limit"
		].includes(flag)) return {
			kind: "error",
			message: `Unknown option "${flag}".`
		};
		if (value === void 0 || value.startsWith("--")) return {
			kind: "error",
			message: `${flag} needs a value.`
		};
		i++;
		if (flag === "--data") config.dataDir = resolve(cwd, value);
		else if (flag === "--host") config.host = value;
		else if (flag === "--port") {
			const port = Number(value);
			if (!Number.isInteger(port) || port < 0 || port > 65535) return {
				kind: "error",
				message: `--port must be a whole number from 0 to 65535; got "${value}".`
			};
			config.port = port;
		} else if (flag === "--publish-limit") {
			const n = Number(value);
			if (!Number.isInteger(n) || n < 1) return {
				kind: "error",
				message: `--publish-limit must be a whole number of at least 1; got "${value}".`
			};
			limits.publish = {
				...limits.publish,
				perHour: n
			};
		} else {
			const bytes = parseSize(value);
			if (bytes === void 0) return {
				kind: "error",
				message: `${flag} must be a size such as 50M or 2G; got "${value}".`
			};
			if (flag === "--max-upload") limits.maxSceneBytes = bytes;
			else limits.maxDocumentBytes = bytes;
		}
	}
	return {
		kind: "run",
		config
	};
}
// web/server/problem.ts
/**
* A request the share server refuses: an HTTP status, a stable machine-readable code and a
* sentence for the user. Sent as `{ "error": { "code", "message", … } }` (http.ts); the editor
* shows the message as it is.
*/
var Problem = class extends Error {
	status;
	code;
	extra;
	headers;
	constructor(status, code, message, extra = {}, headers = {}) {
		super(message);
		this.status = status;
		this.code = code;
		this.extra = extra;
		this.headers = headers;
		this.name = "Problem";
	}
};
/** Bytes as a short human-readable size: 512 B, 4.5 KiB, 1 MiB, 256 MiB. */
function formatBytes(bytes) {
	if (bytes < 1024) return `${bytes} B`;
	const units = [
		"KiB",
		"MiB",
		"GiB",
		"TiB"
	];
	let value = bytes / 1024;
	let unit = 0;
	while (value >= 1024 && unit < units.length - 1) {
		value /= 1024;
		unit++;
	}
	return `${Number(value.toFixed(value < 10 ? 1 : 0))} ${units[unit]}`;
}
var SHOT_ID_PATTERN = /^[A-Za-z0-9_-]{16}$/;
var SHA256_HEX_PATTERN = /^[0-9a-f]{64}$/;
function newShotId() {
	return randomBytes(12).toString("base64url");
}
function newDeleteToken() {
	return randomBytes(32).toString("base64url");
}
/** Lowercase hex SHA-256 of a token, as stored. */
function tokenDigest(token) {
	return createHash("sha256").update(token, "utf8").digest("hex");
}
/** True when `token` hashes to `digest`, compared in constant time. */
function tokenMatches(token, digest) {
	const a = Buffer.from(tokenDigest(token), "hex");
	const b = Buffer.from(digest, "hex");
	return a.length === b.length && timingSafeEqual(a, b);
}
// web/server/httpKit.ts
/** On every response. */
var SECURITY_HEADERS = {
	"X-Content-Type-Options": "nosniff",
	"Referrer-Policy": "same-origin",
	"X-Frame-Options": "SAMEORIGIN",
	"Cross-Origin-Resource-Policy": "same-origin"
};
/** On API responses and user uploads: nothing in them may ever run as a page. */
var SANDBOX_HEADERS = { "Content-Security-Policy": "default-src 'none'; sandbox" };
function sendJson(res, status, body, headers = {}) {
	const text = JSON.stringify(body);
	res.writeHead(status, {
		...SECURITY_HEADERS,
		...SANDBOX_HEADERS,
		"Content-Type": "application/json; charset=utf-8",
		"Content-Length": String(Buffer.byteLength(text)),
		"Cache-Control": "no-store",
		...headers
	});
	res.end(res.req.method === "HEAD" ? void 0 : text);
}
function sendProblem(res, problem, closeConnection) {
	const headers = { ...problem.headers };
	if (closeConnection) headers.Connection = "close";
	sendJson(res, problem.status, { error: {
		code: problem.code,
		message: problem.message,
		...problem.extra
	} }, headers);
}
/** A response with no body (HEAD answers, 204, 304). */
function sendEmpty(res, status, headers = {}) {
	res.writeHead(status, {
		...SECURITY_HEADERS,
		...SANDBOX_HEADERS,
		"Cache-Control": "no-store",
		...headers
	});
	res.end();
}
/** The declared body length, or undefined when the client streams without one. */
function declaredLength(req) {
	const header = req.headers["content-length"];
	if (header === void 0) return void 0;
	const n = Number(header);
	return Number.isSafeInteger(n) && n >= 0 ? n : void 0;
}
/** Reads the whole body as UTF-8 text, refusing more than `max` bytes (before reading when declared). */
async function readText(req, max, tooLarge) {
	const declared = declaredLength(req);
	if (declared !== void 0 && declared > max) throw tooLarge(declared);
	const chunks = [];
	let size = 0;
	for await (const chunk of req) {
		size += chunk.length;
		if (size > max) throw tooLarge(void 0);
		chunks.push(chunk);
	}
	try {
		return new TextDecoder("utf-8", { fatal: true }).decode(Buffer.concat(chunks));
	} catch {
		throw new Problem(400, "invalid-text", "The request body is not valid UTF-8 text.");
	}
}
/** The client's address (the first X-Forwarded-For entry when the server sits behind a trusted proxy). */
function clientAddress(req, trustProxy) {
	if (trustProxy) {
		const forwarded = req.headers["x-forwarded-for"];
		const first = (Array.isArray(forwarded) ? forwarded[0] : forwarded)?.split(",")[0]?.trim();
		if (first) return first;
	}
	return req.socket.remoteAddress ?? "unknown";
}
/**
* Refuses a state-changing request sent by a page of another origin. Browsers send Origin on
* every cross-origin POST/PUT/DELETE; same-origin pages and tools such as curl are allowed.
*/
function requireSameOrigin(req) {
	const origin = req.headers.origin;
	if (origin === void 0) return;
	let host;
	try {
		host = new URL(origin).host;
	} catch {
		host = "";
	}
	if (host === "" || host !== req.headers.host) throw new Problem(403, "cross-origin", `Requests from other web sites are not accepted (Origin ${origin.slice(0, 100)}); publish from the editor this server serves.`);
}
/** The bearer token of an Authorization header, if any. */
function bearerToken(req) {
	return /^Bearer\s+(\S+)$/i.exec(req.headers.authorization ?? "")?.[1];
}
// web/server/rateLimit.ts
var HOUR_MS = 36e5;
/** Above this many buckets, full (idle) ones are dropped before adding another. */
var PRUNE_ABOVE = 1e4;
var RateLimiter = class {
	rule;
	now;
	buckets = /* @__PURE__ */ new Map();
	constructor(rule, now = Date.now) {
		this.rule = rule;
		this.now = now;
	}
	/** Takes one request from `client`'s bucket. */
	take(client) {
		const { burst, perHour } = this.rule;
		const t = this.now();
		let bucket = this.buckets.get(client);
		if (!bucket) {
			if (this.buckets.size >= PRUNE_ABOVE) this.prune(t);
			bucket = {
				tokens: burst,
				at: t
			};
			this.buckets.set(client, bucket);
		}
		bucket.tokens = Math.min(burst, bucket.tokens + (t - bucket.at) * perHour / HOUR_MS);
		bucket.at = t;
		if (bucket.tokens >= 1) {
			bucket.tokens -= 1;
			return { ok: true };
		}
		const waitMs = (1 - bucket.tokens) * HOUR_MS / perHour;
		return {
			ok: false,
			retryAfterSeconds: Math.max(1, Math.ceil(waitMs / 1e3))
		};
	}
	/** Drops buckets that have refilled completely (they behave exactly like new ones). */
	prune(t) {
		const { burst, perHour } = this.rule;
		for (const [client, b] of this.buckets) if (b.tokens + (t - b.at) * perHour / HOUR_MS >= burst) this.buckets.delete(client);
	}
};
// web/model/describe.ts
/** Short, plain descriptions of untrusted values for issue messages. Never interprets strings. */
var MAX_SHOWN_STRING = 40;
/** e.g. `200`, `NaN`, `"abc"`, `an array`, `an object`, `nothing` (undefined). */
function describeValue(value) {
	if (value === void 0) return "nothing";
	if (value === null) return "null";
	if (typeof value === "number") return String(value);
	if (typeof value === "string") {
		const shown = value.length > MAX_SHOWN_STRING ? `${value.slice(0, MAX_SHOWN_STRING)}…` : value;
		return `the text ${JSON.stringify(shown)}`;
	}
	if (typeof value === "boolean") return String(value);
	if (Array.isArray(value)) return `a list of ${value.length}`;
	if (typeof value === "object") return "an object";
	return `a ${typeof value}`;
}
/** A list of allowed strings for a message: `"a", "b" or "c"`. */
function describeChoices(choices) {
	const quoted = choices.map((c) => JSON.stringify(c));
	if (quoted.length <= 1) return quoted.join("");
	return `${quoted.slice(0, -1).join(", ")} or ${quoted[quoted.length - 1]}`;
}
function isPlainObject(value) {
	return typeof value === "object" && value !== null && !Array.isArray(value);
}
// web/model/schema.ts
/**
* The camera document's types, defaults and limits (version 1).
*
* Conventions (stated once for the whole model):
* - Time in **seconds**. Keyframe times strictly increase once sorted.
* - Positions in **scene units**; world is right-handed, **Y up**.
* - The camera looks **from `eye` to `poi`** (point of interest). `up` is any
*   vector not parallel to that view direction; it only sets the roll.
* - `fov` is the **vertical** field of view in **degrees** (three.js `PerspectiveCamera.fov`).
*
* `document.ts` re-exports everything here; import from there.
*/
var DOCUMENT_FORMAT = "optflowcam-document";
var METHODS = [
	"optflowcam",
	"linear",
	"transformation",
	"euclidean-catmull-rom"
];
var PARAMETRIZATIONS = [
	"uniform",
	"centripetal",
	"chordal"
];
var KEYFRAME_ORIGINS = ["user", "inserted"];
var TIMING_MODES = ["keyframes", "constant-speed"];
var EASES = ["none", "in-out"];
/** Keyframe timing without easing: the camera is at each keyframe at its time. Documents without `timing` get this. */
var DEFAULT_TIMING = Object.freeze({
	mode: "keyframes",
	ease: "none"
});
var DEFAULT_SETTINGS = Object.freeze({
	method: "optflowcam",
	parametrization: "centripetal",
	rho: Math.SQRT2,
	fps: 30,
	aspect: 16 / 9,
	timing: DEFAULT_TIMING
});
/** Allowed ranges, all inclusive. */
var LIMITS = Object.freeze({
	/** Vertical field of view, degrees. */
	fovMin: .01,
	fovMax: 179,
	rhoMin: .1,
	rhoMax: 10,
	fpsMin: 1,
	fpsMax: 240,
	aspectMin: .1,
	aspectMax: 10,
	maxKeyframes: 1e3,
	/** Largest allowed |component| of eye, poi and up, scene units. */
	maxAbsCoordinate: 1e30,
	/** Keyframe times lie in [0, maxTime] seconds (about 11.6 days). */
	maxTime: 1e6,
	/** Longest keyframe id / sample-scene id, characters. */
	maxIdLength: 64,
	/** Longest scene file name, characters. */
	maxFileNameLength: 255
});
/** Ids are opaque data: 1–64 of the characters A–Z a–z 0–9 `_` `-`. */
var ID_PATTERN = /^[A-Za-z0-9_-]{1,64}$/;
/** A SHA-256 digest as 64 lowercase hexadecimal digits. */
var SHA256_PATTERN = /^[0-9a-f]{64}$/;
/**
* POI counts as equal to the eye when |poi − eye| ≤ this × max(|eye|, |poi|)
* (or both are the zero vector). Relative, so it works at every scene scale.
*/
var SAME_POINT_RELATIVE_TOLERANCE = 1e-12;
/**
* `up` counts as parallel to the view direction when the sine of the angle
* between them is at most this (≈ 6e-5 degrees).
*/
var UP_PARALLEL_SINE_TOLERANCE = 1e-6;
// web/model/migrate.ts
/**
* Document versions and migration to the current version.
*
* Policy: every saved document carries `format` and `version`. A change to the
* format bumps the version and adds `migrations[old] = (doc) => doc` turning a
* version-`old` object into a version-`old + 1` object. Migrations run in a chain
* before validation, work on untrusted input and never throw; validation of the
* final result reports what is still wrong. Documents from a newer version are
* refused, never guessed at.
*
* Version 0 is not a saved format but the lenient import of hand-written files:
* a bare array of keyframes, or `{ keyframes, settings?, scene? }` without
* `format`/`version`. Missing fields get defaults.
*/
/** `migrations[v]` turns a version-`v` document into a version-`v + 1` document. */
var migrations = Object.freeze({ 0: fromVersion0 });
/** Finds the input's version and migrates it to {@link DOCUMENT_VERSION}. The result still needs validation. */
function migrateToCurrent(input) {
	const detected = detectVersion(input);
	if (!detected.ok) return detected;
	let doc = input;
	for (let v = detected.version; v < 1; v++) doc = migrations[v](doc);
	return {
		ok: true,
		document: doc,
		from: detected.version
	};
}
function detectVersion(input) {
	if (Array.isArray(input)) return {
		ok: true,
		version: 0
	};
	if (!isPlainObject(input)) return refuse("", `A camera document must be a JSON object; got ${describeValue(input)}.`);
	if (!("format" in input) && !("version" in input)) {
		if ("keyframes" in input) return {
			ok: true,
			version: 0
		};
		return refuse("", `This is not a camera document: it has no "format": "${DOCUMENT_FORMAT}", no "version" and no "keyframes".`);
	}
	if (input.format !== "optflowcam-document") return refuse("format", `Must be "${DOCUMENT_FORMAT}"; got ${describeValue(input.format)}. This file is not a camera document of this editor.`);
	const version = input.version;
	if (typeof version !== "number" || !Number.isInteger(version)) return refuse("version", `Must be a whole number (this editor reads version 1); got ${describeValue(version)}.`);
	if (version > 1) return refuse("version", `This document is from a newer version ${version} of the editor; this editor reads version 1. Open it in a newer editor.`);
	if (version < 0 || version < 1 && !(version in migrations)) return refuse("version", `Version ${version} is unknown; this editor reads versions 0 to 1.`);
	return {
		ok: true,
		version
	};
}
function refuse(path, message) {
	return {
		ok: false,
		issues: [{
			path,
			message
		}]
	};
}
/** Version 0 → 1: wraps bare keyframe arrays and fills every missing field with its default. */
function fromVersion0(input) {
	const source = Array.isArray(input) ? { keyframes: input } : isPlainObject(input) ? input : {};
	const settings = source.settings === void 0 ? { ...DEFAULT_SETTINGS } : isPlainObject(source.settings) ? {
		...DEFAULT_SETTINGS,
		...source.settings
	} : source.settings;
	return {
		format: DOCUMENT_FORMAT,
		version: 1,
		scene: source.scene === void 0 ? { kind: "none" } : source.scene,
		settings,
		keyframes: Array.isArray(source.keyframes) ? fillKeyframeDefaults(source.keyframes) : source.keyframes
	};
}
/**
* Missing `id` → `k1`, `k2`… (skipping ids in use); `up` → [0, 1, 0]; `fov` → DEFAULT_FOV;
* `origin` → "user"; `time` → index × DEFAULT_KEY_SPACING, but only when no keyframe has a time
* (a partly timed list is left for validation to report).
*/
function fillKeyframeDefaults(keys) {
	const usedIds = new Set(keys.map((k) => isPlainObject(k) ? k.id : void 0).filter((id) => typeof id === "string"));
	const anyTimed = keys.some((k) => isPlainObject(k) && k.time !== void 0);
	let nextId = 1;
	const freshId = () => {
		while (usedIds.has(`k${nextId}`)) nextId++;
		const id = `k${nextId}`;
		usedIds.add(id);
		return id;
	};
	return keys.map((k, i) => {
		if (!isPlainObject(k)) return k;
		return {
			...k,
			id: k.id === void 0 ? freshId() : k.id,
			time: k.time === void 0 && !anyTimed ? i * 2 : k.time,
			up: k.up === void 0 ? [
				0,
				1,
				0
			] : k.up,
			fov: k.fov === void 0 ? 50 : k.fov,
			origin: k.origin === void 0 ? "user" : k.origin
		};
	});
}
/** Validates a version-1 document object (format and version are checked too). */
function validateDocumentV1(raw) {
	const issues = [];
	if (!isPlainObject(raw)) return fail$1([{
		path: "",
		message: `A camera document must be a JSON object; got ${describeValue(raw)}.`
	}]);
	if (raw.format !== "optflowcam-document") issues.push({
		path: "format",
		message: `Must be "${DOCUMENT_FORMAT}"; got ${describeValue(raw.format)}.`
	});
	if (raw.version !== 1) issues.push({
		path: "version",
		message: `Must be 1; got ${describeValue(raw.version)}.`
	});
	const scene = readScene(raw.scene, "scene", issues);
	const settings = readSettings(raw.settings, "settings", issues);
	const keyframes = readKeyframes(raw.keyframes, "keyframes", issues);
	if (issues.length > 0 || !scene || !settings || !keyframes) return fail$1(issues);
	return {
		ok: true,
		document: {
			format: DOCUMENT_FORMAT,
			version: 1,
			scene,
			settings,
			keyframes
		}
	};
}
function fail$1(issues) {
	if (issues.length <= 50) return {
		ok: false,
		issues
	};
	const shown = issues.slice(0, 50);
	shown.push({
		path: "",
		message: `…and ${issues.length - 50} more problems not listed.`
	});
	return {
		ok: false,
		issues: shown
	};
}
function readScene(raw, path, issues) {
	const kinds = "one of { \"kind\": \"sample\", \"id\" }, { \"kind\": \"file\", \"name\", \"sha256\" } or { \"kind\": \"none\" }";
	if (!isPlainObject(raw)) {
		issues.push({
			path,
			message: `Must be a scene reference, ${kinds}; got ${describeValue(raw)}.`
		});
		return;
	}
	switch (raw.kind) {
		case "none": return { kind: "none" };
		case "sample": {
			const id = readId(raw.id, `${path}.id`, issues);
			return id === void 0 ? void 0 : {
				kind: "sample",
				id
			};
		}
		case "file": {
			const name = readFileName(raw.name, `${path}.name`, issues);
			const sha256 = raw.sha256;
			if (typeof sha256 !== "string" || !SHA256_PATTERN.test(sha256)) {
				issues.push({
					path: `${path}.sha256`,
					message: `Must be the file's SHA-256 digest as 64 lowercase hexadecimal digits; got ${describeValue(sha256)}.`
				});
				return;
			}
			return name === void 0 ? void 0 : {
				kind: "file",
				name,
				sha256
			};
		}
		default:
			issues.push({
				path: `${path}.kind`,
				message: `Must be "sample", "file" or "none"; got ${describeValue(raw.kind)}.`
			});
			return;
	}
}
function readSettings(raw, path, issues) {
	if (!isPlainObject(raw)) {
		issues.push({
			path,
			message: `Must be an object with method, parametrization, rho, fps, aspect and (optionally) timing; got ${describeValue(raw)}.`
		});
		return;
	}
	const before = issues.length;
	const method = readChoice(raw.method, `${path}.method`, METHODS, issues);
	const parametrization = readChoice(raw.parametrization, `${path}.parametrization`, PARAMETRIZATIONS, issues);
	const rho = readNumber(raw.rho, `${path}.rho`, LIMITS.rhoMin, LIMITS.rhoMax, "The zoom-out amount rho", "", issues);
	const fps = readNumber(raw.fps, `${path}.fps`, LIMITS.fpsMin, LIMITS.fpsMax, "Frames per second", "", issues);
	const aspect = readNumber(raw.aspect, `${path}.aspect`, LIMITS.aspectMin, LIMITS.aspectMax, "The aspect ratio (width / height)", "", issues);
	const timing = readTiming(raw.timing, `${path}.timing`, issues);
	if (issues.length > before) return void 0;
	return {
		method,
		parametrization,
		rho,
		fps,
		aspect,
		timing
	};
}
/** `timing` is optional (added within version 1): absent → {@link DEFAULT_TIMING}; a present `timing` needs both fields. */
function readTiming(raw, path, issues) {
	if (raw === void 0) return { ...DEFAULT_TIMING };
	if (!isPlainObject(raw)) {
		issues.push({
			path,
			message: `Must be an object { "mode", "ease" } (or left out for keyframe timing); got ${describeValue(raw)}.`
		});
		return;
	}
	const mode = readChoice(raw.mode, `${path}.mode`, TIMING_MODES, issues);
	const ease = readChoice(raw.ease, `${path}.ease`, EASES, issues);
	return mode === void 0 || ease === void 0 ? void 0 : {
		mode,
		ease
	};
}
function readKeyframes(raw, path, issues) {
	if (!Array.isArray(raw)) {
		issues.push({
			path,
			message: `Must be a list of keyframes (it may be empty); got ${describeValue(raw)}.`
		});
		return;
	}
	if (raw.length > LIMITS.maxKeyframes) {
		issues.push({
			path,
			message: `Has ${raw.length} keyframes; at most ${LIMITS.maxKeyframes} are allowed.`
		});
		return;
	}
	const before = issues.length;
	const valid = raw.map((k, i) => ({
		index: i,
		key: readKeyframe(k, `${path}[${i}]`, issues)
	})).filter((r) => r.key !== void 0);
	reportDuplicates(valid, "id", (k) => k.id, (k) => `Id "${k.id}"`, "each keyframe needs its own id", issues);
	const sorted = [...valid].sort((a, b) => a.key.time - b.key.time || a.index - b.index);
	reportDuplicates(sorted, "time", (k) => k.time, (k) => `Time ${k.time} s`, "keyframe times must all differ", issues);
	if (issues.length > before) return void 0;
	return sorted.map((r) => r.key);
}
/** One issue per keyframe that shares `field` with another, naming the other one (input indices). */
function reportDuplicates(entries, field, value, what, rule, issues) {
	const byValue = /* @__PURE__ */ new Map();
	for (const e of entries) {
		const list = byValue.get(value(e.key)) ?? [];
		list.push(e.index);
		byValue.set(value(e.key), list);
	}
	for (const e of entries) {
		const others = byValue.get(value(e.key)).filter((i) => i !== e.index);
		if (others.length === 0) continue;
		const names = others.map((i) => `keyframes[${i}]`).join(", ");
		issues.push({
			path: `keyframes[${e.index}].${field}`,
			message: `${what(e.key)} is also used by ${names}; ${rule}.`
		});
	}
}
function readKeyframe(raw, path, issues) {
	if (!isPlainObject(raw)) {
		issues.push({
			path,
			message: `Must be a keyframe object (id, time, eye, poi, up, fov, origin); got ${describeValue(raw)}.`
		});
		return;
	}
	const before = issues.length;
	const id = readId(raw.id, `${path}.id`, issues);
	const time = readNumber(raw.time, `${path}.time`, 0, LIMITS.maxTime, "The time", " seconds", issues);
	const eye = readVec3(raw.eye, `${path}.eye`, issues);
	const poi = readVec3(raw.poi, `${path}.poi`, issues);
	const up = readVec3(raw.up, `${path}.up`, issues);
	const fov = readNumber(raw.fov, `${path}.fov`, LIMITS.fovMin, LIMITS.fovMax, "The vertical field of view", " degrees", issues);
	const origin = readChoice(raw.origin, `${path}.origin`, KEYFRAME_ORIGINS, issues);
	if (eye && poi) {
		if (samePoint(eye, poi)) issues.push({
			path: `${path}.poi`,
			message: "The point of interest is at the eye; it must be away from the eye so the camera has a view direction."
		});
		else if (up && upParallelToView(up, eye, poi)) issues.push({
			path: `${path}.up`,
			message: "The up vector is zero or parallel to the view direction (eye to poi); it must point sideways from the view so it can set the roll."
		});
	}
	if (issues.length > before) return void 0;
	return {
		id,
		time,
		eye,
		poi,
		up,
		fov,
		origin
	};
}
function readId(raw, path, issues) {
	if (typeof raw === "string" && ID_PATTERN.test(raw)) return raw;
	issues.push({
		path,
		message: `Must be an id of 1 to ${LIMITS.maxIdLength} characters from A–Z, a–z, 0–9, "_" and "-"; got ${describeValue(raw)}.`
	});
}
function readFileName(raw, path, issues) {
	if (typeof raw === "string" && raw.length >= 1 && raw.length <= LIMITS.maxFileNameLength && !/[\u0000-\u001f\u007f]/.test(raw)) return raw;
	issues.push({
		path,
		message: `Must be a file name of 1 to ${LIMITS.maxFileNameLength} characters without control characters; got ${describeValue(raw)}.`
	});
}
function readChoice(raw, path, choices, issues) {
	if (typeof raw === "string" && choices.includes(raw)) return raw;
	issues.push({
		path,
		message: `Must be ${describeChoices(choices)}; got ${describeValue(raw)}.`
	});
}
function readNumber(raw, path, min, max, what, unit, issues) {
	if (typeof raw === "number" && Number.isFinite(raw) && raw >= min && raw <= max) return raw;
	issues.push({
		path,
		message: `${what} must be a number from ${min} to ${max}${unit}; got ${describeValue(raw)}.`
	});
}
function readVec3(raw, path, issues) {
	const limit = LIMITS.maxAbsCoordinate;
	if (!Array.isArray(raw) || raw.length !== 3) {
		issues.push({
			path,
			message: `Must be a list of 3 numbers [x, y, z]; got ${describeValue(raw)}.`
		});
		return;
	}
	const before = issues.length;
	raw.forEach((c, i) => {
		if (typeof c !== "number" || !Number.isFinite(c) || Math.abs(c) > limit) issues.push({
			path: `${path}[${i}]`,
			message: `Must be a finite number with magnitude at most ${limit}; got ${describeValue(c)}.`
		});
	});
	if (issues.length > before) return void 0;
	return [
		raw[0],
		raw[1],
		raw[2]
	];
}
function norm(v) {
	const scale = Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));
	if (scale === 0) return 0;
	return scale * Math.hypot(v[0] / scale, v[1] / scale, v[2] / scale);
}
function unit(v) {
	const n = norm(v);
	if (n === 0 || !Number.isFinite(n)) return void 0;
	return [
		v[0] / n,
		v[1] / n,
		v[2] / n
	];
}
/** True when |poi − eye| ≤ SAME_POINT_RELATIVE_TOLERANCE · max(|eye|, |poi|), or both are zero. */
function samePoint(eye, poi) {
	return norm([
		poi[0] - eye[0],
		poi[1] - eye[1],
		poi[2] - eye[2]
	]) <= SAME_POINT_RELATIVE_TOLERANCE * Math.max(norm(eye), norm(poi));
}
/** True when `up` is zero or the sine of its angle to `poi − eye` is at most UP_PARALLEL_SINE_TOLERANCE. */
function upParallelToView(up, eye, poi) {
	const u = unit(up);
	const a = unit([
		poi[0] - eye[0],
		poi[1] - eye[1],
		poi[2] - eye[2]
	]);
	if (!u || !a) return true;
	return norm([
		u[1] * a[2] - u[2] * a[1],
		u[2] * a[0] - u[0] * a[2],
		u[0] * a[1] - u[1] * a[0]
	]) <= UP_PARALLEL_SINE_TOLERANCE;
}
// web/model/document.ts
/**
* The camera document: one plain, versioned, JSON-serialisable object.
* Autosave, JSON export and share links all serialise this same object and read
* it back through {@link parseDocument} (migrate, then validate).
*
* Types, defaults and limits live in schema.ts and are re-exported here; units and
* conventions are stated there once.
*/
/**
* Validates and migrates untrusted input (from JSON.parse, autosave, a share link).
* On success the document is a fresh object (unknown fields dropped, keyframes
* sorted by time); `migratedFrom` is set when the input was an older version.
* Never throws, on anything.
*/
function parseDocument(input) {
	try {
		const migrated = migrateToCurrent(input);
		if (!migrated.ok) return migrated;
		const validated = validateDocumentV1(migrated.document);
		if (!validated.ok) return validated;
		return migrated.from < validated.document.version ? {
			ok: true,
			document: validated.document,
			migratedFrom: migrated.from
		} : {
			ok: true,
			document: validated.document
		};
	} catch (error) {
		return {
			ok: false,
			issues: [{
				path: "",
				message: `The document could not be read: ${error instanceof Error ? error.message : String(error)}`
			}]
		};
	}
}
// web/server/keyedLock.ts
/**
* Runs async tasks one at a time per key (here: per scene hash), so committing an upload and
* collecting an unused scene never interleave for the same file. In-process only: one server
* owns a data directory (sqliteIndex.ts takes an exclusive lock on it).
*/
var KeyedLock = class {
	tails = /* @__PURE__ */ new Map();
	run(key, task) {
		const result = (this.tails.get(key) ?? Promise.resolve()).then(task, task);
		const tail = result.catch(() => void 0);
		this.tails.set(key, tail);
		tail.then(() => {
			if (this.tails.get(key) === tail) this.tails.delete(key);
		});
		return result;
	}
};
// web/server/sceneCheck.ts
var GLB_MAGIC = 0x46546c67;
var GLB_VERSION = 2;
var CHUNK_JSON = 0x4e4f534a;
var UTF8_BOM = "﻿";
var fail = (message, reason = "invalid") => ({
	ok: false,
	reason,
	message
});
/** Checks an upload of `size` bytes. Never throws for bad content. */
async function checkScene(read, size) {
	if (size === 0) return fail("The scene file is empty.");
	const head = await read(0, 20);
	const view = new DataView(head.buffer, head.byteOffset, head.byteLength);
	if (head.length >= 4 && view.getUint32(0, true) === GLB_MAGIC) return checkGlb(read, view, size);
	if (new TextDecoder().decode(head).replace(UTF8_BOM, "").trimStart()[0] === "{") return checkGltfJson(await read(0, size), "gltf");
	return fail("The scene is neither a GLB (binary glTF) nor a glTF JSON file; only glTF 2.0 scenes can be published.", "not-gltf");
}
async function checkGlb(read, view, size) {
	if (view.byteLength < 20) return fail(`The GLB file is truncated (${size} bytes, shorter than its header).`);
	const version = view.getUint32(4, true);
	if (version !== GLB_VERSION) return fail(`The GLB file has container version ${version}; only glTF 2.0 (version 2) is supported.`);
	const declared = view.getUint32(8, true);
	if (declared !== size) return fail(`The GLB header says the file is ${declared} bytes, but ${size} bytes were uploaded (truncated or padded file).`);
	const jsonLength = view.getUint32(12, true);
	if (view.getUint32(16, true) !== CHUNK_JSON) return fail("The GLB file does not start with a JSON chunk.");
	if (jsonLength === 0 || 20 + jsonLength > size) return fail("The GLB file’s JSON chunk runs past the end of the file.");
	return checkGltfJson(await read(20, jsonLength), "glb");
}
function checkGltfJson(bytes, format) {
	const where = format === "glb" ? "The GLB file’s JSON chunk" : "The glTF file";
	let json;
	try {
		json = JSON.parse(new TextDecoder("utf-8", { fatal: true }).decode(bytes).replace(UTF8_BOM, ""));
	} catch (error) {
		return fail(`${where} is not valid UTF-8 JSON (${error instanceof Error ? error.message : String(error)}).`);
	}
	if (!isObject(json)) return fail(`${where} is not a JSON object.`);
	const asset = json.asset;
	const version = isObject(asset) ? asset.version : void 0;
	if (typeof version !== "string") return fail(`${where} has no asset.version; it is not a glTF 2.0 document.`);
	if (!/^2\.\d+$/.test(version)) return fail(`${where} has asset.version "${version.slice(0, 20)}"; only glTF 2.x can be published.`);
	const external = firstExternalUri(json);
	if (external) return fail(`The scene refers to the external file "${external.uri.slice(0, 120)}" (${external.path}); a published scene must be self-contained. Export it as a .glb (binary glTF) or with embedded resources.`);
	return {
		ok: true,
		format
	};
}
/** The first buffer or image URI that is not an embedded `data:` URI. */
function firstExternalUri(json) {
	for (const key of ["buffers", "images"]) {
		const list = json[key];
		if (!Array.isArray(list)) continue;
		for (let i = 0; i < list.length; i++) {
			const entry = list[i];
			const uri = isObject(entry) ? entry.uri : void 0;
			if (uri === void 0) continue;
			if (typeof uri !== "string" || !/^data:/i.test(uri)) return {
				uri: String(uri),
				path: `${key}[${i}].uri`
			};
		}
	}
}
function isObject(value) {
	return typeof value === "object" && value !== null && !Array.isArray(value);
}
// web/server/shotService.ts
/**
* What the share API does, independent of HTTP: store a scene by its hash, publish a shot
* (a validated document plus the scene it needs), read it back, delete it with its token,
* and collect scenes no shot uses any more.
*
* Published shots are immutable: there is no update, only publish (a new id) and delete.
* A scene uploaded but not (yet) used by a shot is kept for `sceneGraceMs` after its last
* upload, so a publish in progress never loses its scene to collection.
*/
/** Issues listed in a refusal of an invalid document (the rest are counted). */
var MAX_LISTED_ISSUES = 20;
/** Attempts at a fresh random id before giving up (a clash of 96-bit ids does not happen in practice). */
var ID_ATTEMPTS = 4;
var ShotService = class {
	blobs;
	index;
	limits;
	sceneGraceMs;
	now;
	locks = new KeyedLock();
	constructor(blobs, index, limits, sceneGraceMs, now = Date.now) {
		this.blobs = blobs;
		this.index = index;
		this.limits = limits;
		this.sceneGraceMs = sceneGraceMs;
		this.now = now;
	}
	/** True when the server holds the scene (a publish may then skip uploading it). */
	async hasScene(sha256) {
		return await this.index.scene(sha256) !== void 0;
	}
	/**
	* Stores an upload as the scene `sha256`. The body is streamed to a temporary file while it
	* is hashed and counted; it is refused when too large, when its hash is not `sha256`, or when
	* it is not a self-contained glTF 2.0 scene. `created` is false when the scene was already
	* stored (the upload is then discarded: one copy per content).
	*/
	async putScene(sha256, body, declaredBytes) {
		const max = this.limits.maxSceneBytes;
		if (declaredBytes !== void 0 && declaredBytes > max) throw tooLarge(formatBytes(declaredBytes), max);
		const pending = await this.blobs.begin();
		let committed = false;
		try {
			const hash = createHash("sha256");
			let size = 0;
			for await (const chunk of body) {
				size += chunk.length;
				if (size > max) throw tooLarge(`more than ${formatBytes(max)}`, max);
				hash.update(chunk);
				await pending.write(chunk);
			}
			const digest = hash.digest("hex");
			if (digest !== sha256) throw new Problem(400, "hash-mismatch", `The uploaded bytes have SHA-256 ${digest}, not ${sha256} as the address says; the upload was damaged or the wrong file was sent.`);
			await pending.finish();
			const check = await checkScene((offset, length) => pending.read(offset, length), size);
			if (!check.ok) throw new Problem(check.reason === "not-gltf" ? 415 : 422, "invalid-scene", check.message);
			return await this.locks.run(sha256, async () => {
				const existing = await this.index.scene(sha256);
				if (!existing) {
					await this.blobs.commit(pending, sha256);
					committed = true;
				}
				await this.index.claimScene({
					sha256,
					format: check.format,
					bytes: size,
					claimedAt: this.now()
				});
				return {
					created: !existing,
					bytes: size,
					format: check.format
				};
			});
		} finally {
			if (!committed) await pending.discard();
		}
	}
	/** The bytes of a stored scene, or null. */
	async openScene(sha256) {
		const record = await this.index.scene(sha256);
		if (!record) return null;
		const opened = await this.blobs.open(sha256);
		if (!opened) throw new Error(`The index lists scene ${sha256}, but its file is missing from the store.`);
		return {
			...opened,
			format: record.format
		};
	}
	/**
	* Publishes a document (its JSON text, at most `maxDocumentBytes`), validated with the
	* editor's own rules (web/model parseDocument). A document made for a scene file needs that
	* scene on the server first.
	*/
	async publish(text) {
		let json;
		try {
			json = JSON.parse(text);
		} catch (error) {
			throw new Problem(400, "invalid-json", `The document is not valid JSON: ${error instanceof Error ? error.message : String(error)}`);
		}
		const parsed = parseDocument(json);
		if (!parsed.ok) {
			const shown = parsed.issues.slice(0, MAX_LISTED_ISSUES);
			throw new Problem(422, "invalid-document", `The camera document is not valid: ${shown.map((i) => i.path ? `${i.path}: ${i.message}` : i.message).join("; ")}${parsed.issues.length > shown.length ? ` (and ${parsed.issues.length - shown.length} more)` : ""}`, { issues: shown });
		}
		const document = parsed.document;
		const sceneSha256 = document.scene.kind === "file" ? document.scene.sha256 : null;
		const canonical = JSON.stringify(document);
		for (let attempt = 0; attempt < ID_ATTEMPTS; attempt++) {
			const id = newShotId();
			const deleteToken = newDeleteToken();
			const createdAt = this.now();
			const outcome = await this.index.insertShot({
				id,
				document: canonical,
				sceneSha256,
				deleteTokenDigest: tokenDigest(deleteToken),
				createdAt
			});
			if (outcome === "ok") return {
				id,
				deleteToken,
				createdAt
			};
			if (outcome === "scene-missing" && document.scene.kind === "file") throw new Problem(409, "scene-missing", `The scene "${document.scene.name}" is not on the server; upload it first (PUT /api/scenes/${document.scene.sha256}).`, { sha256: document.scene.sha256 });
		}
		throw new Error("Could not find a free shot id.");
	}
	async shot(id) {
		const record = await this.index.shot(id);
		if (!record) return null;
		const parsed = parseDocument(JSON.parse(record.document));
		if (!parsed.ok) throw new Error(`The stored document of shot ${id} no longer validates: ${parsed.issues[0]?.message ?? "unknown problem"}`);
		const scene = record.sceneSha256 === null ? null : await this.index.scene(record.sceneSha256);
		return {
			id,
			createdAt: record.createdAt,
			document: parsed.document,
			scene: scene ? {
				sha256: scene.sha256,
				format: scene.format,
				bytes: scene.bytes
			} : null
		};
	}
	/** Deletes a shot when `token` is its delete token; its scene goes once no shot uses it. */
	async deleteShot(id, token) {
		const record = await this.index.shot(id);
		if (!record) throw unknownShot(id);
		if (!token) throw new Problem(401, "token-required", "Deleting a published shot needs its delete token (from the delete link the publisher got).", {}, { "WWW-Authenticate": "Bearer" });
		if (!tokenMatches(token, record.deleteTokenDigest)) throw new Problem(403, "wrong-token", "This delete token does not belong to this shot; nothing was deleted.");
		await this.index.deleteShot(id);
		if (record.sceneSha256) await this.collectScene(record.sceneSha256, this.now() - this.sceneGraceMs);
	}
	/**
	* Removes what nothing needs: scenes no shot uses (last uploaded before the grace period),
	* scene files without an index row (a crash between the file and its row), and stale
	* temporary uploads. Returns how many scenes and temporary files went.
	*/
	async collect() {
		const before = this.now() - this.sceneGraceMs;
		let scenes = 0;
		for (const sha256 of await this.index.unusedScenes(before)) if (await this.collectScene(sha256, before)) scenes++;
		for (const blob of await this.blobs.list()) {
			if (blob.modifiedAt >= before) continue;
			if (await this.locks.run(blob.sha256, async () => {
				if (await this.index.scene(blob.sha256)) return false;
				await this.blobs.remove(blob.sha256);
				return true;
			})) scenes++;
		}
		return {
			scenes,
			temporary: await this.blobs.discardStale(before)
		};
	}
	collectScene(sha256, before) {
		return this.locks.run(sha256, async () => {
			if (!await this.index.forgetScene(sha256, before)) return false;
			await this.blobs.remove(sha256);
			return true;
		});
	}
};
function unknownShot(id) {
	return new Problem(404, "unknown-shot", `There is no published shot "${id.slice(0, 40)}" on this server (the link is wrong, or the shot was deleted).`);
}
function tooLarge(size, max) {
	return new Problem(413, "scene-too-large", `The scene is ${size}; this server accepts scenes up to ${formatBytes(max)} (its --max-upload).`, { maxBytes: max });
}
// web/server/api.ts
var SERVICE_NAME = "optflowcam-share";
/** Where the editor opens a shot, and its player view. */
var shotPath = (id) => `/s/${id}`;
var ShareApi = class {
	service;
	limits;
	limiters;
	constructor(service, limits) {
		this.service = service;
		this.limits = limits;
		this.limiters = {
			read: new RateLimiter(limits.read),
			upload: new RateLimiter(limits.upload),
			publish: new RateLimiter(limits.publish)
		};
	}
	/** Handles a request under /api/. `client` identifies the sender for rate limits. */
	async handle(req, res, path, client) {
		const method = req.method ?? "GET";
		if (path === "/api/info") {
			this.allow(method, ["GET", "HEAD"]);
			this.limit("read", client);
			return sendJson(res, 200, {
				service: SERVICE_NAME,
				apiVersion: 1,
				limits: {
					maxSceneBytes: this.limits.maxSceneBytes,
					maxDocumentBytes: this.limits.maxDocumentBytes
				}
			});
		}
		if (path === "/api/shots") {
			this.allow(method, ["POST"]);
			return this.publish(req, res, client);
		}
		const scene = /^\/api\/scenes\/([^/]*)$/.exec(path);
		if (scene) {
			const sha256 = decodeSegment(scene[1]);
			if (!SHA256_HEX_PATTERN.test(sha256)) throw new Problem(404, "invalid-hash", "Scenes are addressed by their SHA-256 as 64 lowercase hex digits.");
			this.allow(method, [
				"GET",
				"HEAD",
				"PUT"
			]);
			if (method === "PUT") return this.putScene(req, res, sha256, client);
			this.limit("read", client);
			return this.getScene(req, res, sha256);
		}
		const shot = /^\/api\/shots\/([^/]*)$/.exec(path);
		if (shot) {
			const id = decodeSegment(shot[1]);
			if (!SHOT_ID_PATTERN.test(id)) throw unknownShot(id);
			this.allow(method, [
				"GET",
				"HEAD",
				"DELETE"
			]);
			if (method === "DELETE") return this.deleteShot(req, res, id, client);
			this.limit("read", client);
			return this.getShot(res, id);
		}
		throw new Problem(404, "not-found", `There is no API route ${path.slice(0, 100)}.`);
	}
	allow(method, methods) {
		if (!methods.includes(method)) throw new Problem(405, "method-not-allowed", `${method} is not allowed here; use ${methods.join(" or ")}.`, {}, { Allow: methods.join(", ") });
	}
	limit(kind, client) {
		const verdict = this.limiters[kind].take(client);
		if (verdict.ok) return;
		throw new Problem(429, "rate-limited", `Too many ${kind === "publish" ? "publishes and deletes" : kind === "upload" ? "scene uploads" : "requests"} from your address; try again in ${verdict.retryAfterSeconds} s.`, { retryAfterSeconds: verdict.retryAfterSeconds }, { "Retry-After": String(verdict.retryAfterSeconds) });
	}
	async putScene(req, res, sha256, client) {
		requireSameOrigin(req);
		this.limit("upload", client);
		const stored = await this.service.putScene(sha256, req, declaredLength(req));
		sendJson(res, stored.created ? 201 : 200, {
			sha256,
			bytes: stored.bytes,
			format: stored.format,
			created: stored.created,
			url: `/api/scenes/${sha256}`
		});
	}
	async getScene(req, res, sha256) {
		const opened = await this.service.openScene(sha256);
		if (!opened) throw new Problem(404, "unknown-scene", `This server holds no scene with SHA-256 ${sha256}.`);
		const etag = `"${sha256}"`;
		const headers = {
			...SECURITY_HEADERS,
			...SANDBOX_HEADERS,
			"Content-Type": "application/octet-stream",
			"Content-Disposition": `attachment; filename="scene-${sha256.slice(0, 12)}.${opened.format}"`,
			"Cache-Control": "public, max-age=31536000, immutable",
			ETag: etag
		};
		if (req.headers["if-none-match"] === etag || req.method === "HEAD") {
			opened.stream.destroy();
			res.writeHead(req.method === "HEAD" ? 200 : 304, req.method === "HEAD" ? {
				...headers,
				"Content-Length": String(opened.size)
			} : headers);
			res.end();
			return;
		}
		res.writeHead(200, {
			...headers,
			"Content-Length": String(opened.size)
		});
		await new Promise((resolve, reject) => {
			opened.stream.on("error", reject);
			res.on("close", resolve);
			opened.stream.pipe(res);
		});
	}
	async publish(req, res, client) {
		requireSameOrigin(req);
		const type = req.headers["content-type"] ?? "";
		if (!/^application\/json\s*(;|$)/i.test(type)) throw new Problem(415, "not-json", `A camera document must be sent as application/json (got ${type.slice(0, 60) || "no Content-Type"}).`);
		this.limit("publish", client);
		const max = this.limits.maxDocumentBytes;
		const text = await readText(req, max, (bytes) => new Problem(413, "document-too-large", `The camera document is ${bytes === void 0 ? `more than ${formatBytes(max)}` : formatBytes(bytes)}; this server accepts documents up to ${formatBytes(max)} (its --max-document).`, { maxBytes: max }));
		const published = await this.service.publish(text);
		const url = shotPath(published.id);
		sendJson(res, 201, {
			id: published.id,
			createdAt: new Date(published.createdAt).toISOString(),
			url,
			playerUrl: `${url}?player`,
			deleteToken: published.deleteToken,
			deleteUrl: `${url}#delete=${published.deleteToken}`
		}, { Location: `/api/shots/${published.id}` });
	}
	async getShot(res, id) {
		const shot = await this.service.shot(id);
		if (!shot) throw unknownShot(id);
		const url = shotPath(id);
		sendJson(res, 200, {
			id,
			createdAt: new Date(shot.createdAt).toISOString(),
			url,
			playerUrl: `${url}?player`,
			document: shot.document,
			scene: shot.scene && {
				...shot.scene,
				url: `/api/scenes/${shot.scene.sha256}`
			}
		});
	}
	async deleteShot(req, res, id, client) {
		requireSameOrigin(req);
		this.limit("publish", client);
		await this.service.deleteShot(id, bearerToken(req));
		sendEmpty(res, 204);
	}
};
/** Percent-decodes one path segment; a malformed escape yields a string no pattern matches. */
function decodeSegment(segment) {
	try {
		return decodeURIComponent(segment);
	} catch {
		return "\0";
	}
}
// web/server/fileBlobs.ts
/**
* Scene files on the local disk, addressed by SHA-256:
*
*   <data>/scenes/<first two hex digits>/<sha256>   committed scene files (never modified)
*   <data>/tmp/<random>.part                        uploads in progress
*
* An upload is written to tmp/, fsynced, then renamed into scenes/ and the directory fsynced,
* so a crash at any point leaves either no file or the whole file under its hash. Names are
* built only from validated hex hashes and random ids, never from user input.
*/
var PendingFile = class {
	path;
	handle;
	written = 0;
	closed = false;
	constructor(path, handle) {
		this.path = path;
		this.handle = handle;
	}
	async write(chunk) {
		let done = 0;
		while (done < chunk.length) {
			const { bytesWritten } = await this.handle.write(chunk, done, chunk.length - done, this.written + done);
			done += bytesWritten;
		}
		this.written += chunk.length;
	}
	async read(offset, length) {
		const size = Math.max(0, Math.min(length, this.written - offset));
		const buffer = Buffer.alloc(size);
		let done = 0;
		while (done < size) {
			const { bytesRead } = await this.handle.read(buffer, done, size - done, offset + done);
			if (bytesRead === 0) break;
			done += bytesRead;
		}
		return buffer.subarray(0, done);
	}
	async finish() {
		await this.handle.sync();
	}
	async close() {
		if (this.closed) return;
		this.closed = true;
		await this.handle.close();
	}
	async discard() {
		await this.close();
		await rm(this.path, { force: true });
	}
};
/** fsyncs a directory so a rename or unlink in it survives a crash. */
async function syncDirectory(path) {
	const dir = await open(path, "r");
	try {
		await dir.sync();
	} finally {
		await dir.close();
	}
}
var FileSceneBlobs = class FileSceneBlobs {
	scenesDir;
	tmpDir;
	constructor(dataDir) {
		this.scenesDir = join(dataDir, "scenes");
		this.tmpDir = join(dataDir, "tmp");
	}
	static async create(dataDir) {
		const blobs = new FileSceneBlobs(dataDir);
		await mkdir(blobs.scenesDir, { recursive: true });
		await mkdir(blobs.tmpDir, { recursive: true });
		return blobs;
	}
	pathOf(sha256) {
		if (!SHA256_HEX_PATTERN.test(sha256)) throw new Error(`not a SHA-256 hex digest: ${sha256.slice(0, 80)}`);
		return join(this.scenesDir, sha256.slice(0, 2), sha256);
	}
	async begin() {
		const path = join(this.tmpDir, `${randomBytes(12).toString("hex")}.part`);
		return new PendingFile(path, await open(path, "wx+"));
	}
	async commit(pending, sha256) {
		if (!(pending instanceof PendingFile)) throw new Error("FileSceneBlobs.commit: not one of this store’s uploads");
		const target = this.pathOf(sha256);
		const dir = join(this.scenesDir, sha256.slice(0, 2));
		await pending.finish();
		await pending.close();
		await mkdir(dir, { recursive: true });
		await rename(pending.path, target);
		await syncDirectory(dir);
	}
	async open(sha256) {
		const path = this.pathOf(sha256);
		try {
			const { size } = await stat(path);
			return {
				size,
				stream: createReadStream(path)
			};
		} catch (error) {
			if (error.code === "ENOENT") return null;
			throw error;
		}
	}
	async remove(sha256) {
		const path = this.pathOf(sha256);
		await rm(path, { force: true });
		await syncDirectory(join(this.scenesDir, sha256.slice(0, 2)));
	}
	async list() {
		const out = [];
		for (const prefix of await readdir(this.scenesDir)) {
			if (!/^[0-9a-f]{2}$/.test(prefix)) continue;
			for (const name of await readdir(join(this.scenesDir, prefix))) {
				if (!SHA256_HEX_PATTERN.test(name) || !name.startsWith(prefix)) continue;
				const { mtimeMs } = await stat(join(this.scenesDir, prefix, name));
				out.push({
					sha256: name,
					modifiedAt: mtimeMs
				});
			}
		}
		return out;
	}
	async discardStale(before) {
		let removed = 0;
		for (const name of await readdir(this.tmpDir)) {
			const path = join(this.tmpDir, name);
			const { mtimeMs } = await stat(path).catch(() => ({ mtimeMs: 1e400 }));
			if (mtimeMs < before) {
				await rm(path, { force: true });
				removed++;
			}
		}
		return removed;
	}
};
// web/server/sqliteIndex.ts
/**
* The shot index in one SQLite file, `<data>/shots.sqlite` (better-sqlite3): write-ahead log
* with `synchronous = FULL`, so a committed shot survives a crash or power loss; foreign keys
* on, so a shot can only reference a scene row that exists; exclusive locking, so a second
* server on the same data directory fails at start instead of racing this one.
*
* better-sqlite3 is synchronous; each method is one statement or one transaction and returns
* a settled promise to fit the {@link ShotIndex} interface a networked database implements.
*/
var SCHEMA_VERSION = 1;
var SCHEMA = `
CREATE TABLE IF NOT EXISTS scenes (
  sha256 TEXT PRIMARY KEY NOT NULL,
  format TEXT NOT NULL CHECK (format IN ('glb', 'gltf')),
  bytes INTEGER NOT NULL,
  claimed_at INTEGER NOT NULL
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS shots (
  id TEXT PRIMARY KEY NOT NULL,
  document TEXT NOT NULL,
  scene_sha256 TEXT REFERENCES scenes(sha256),
  delete_token_sha256 TEXT NOT NULL,
  created_at INTEGER NOT NULL
);
CREATE INDEX IF NOT EXISTS shots_by_scene ON shots(scene_sha256);
`;
var INDEX_FILE = "shots.sqlite";
var SqliteShotIndex = class {
	db;
	statements;
	constructor(dataDir) {
		const path = join(dataDir, INDEX_FILE);
		this.db = new Database(path, { timeout: 0 });
		try {
			this.db.pragma("locking_mode = EXCLUSIVE");
			this.db.pragma("journal_mode = WAL");
			this.db.pragma("synchronous = FULL");
			this.db.pragma("foreign_keys = ON");
			this.db.exec("BEGIN EXCLUSIVE; COMMIT;");
		} catch (error) {
			this.db.close();
			if (error.code === "SQLITE_BUSY") throw new Error(`The data directory ${dataDir} is in use by another share server (${path} is locked).`);
			throw error;
		}
		const version = this.db.pragma("user_version", { simple: true });
		if (version > SCHEMA_VERSION) {
			this.db.close();
			throw new Error(`${path} was written by a newer share server (schema ${version}; this one reads ${SCHEMA_VERSION}). Upgrade the server; the data is untouched.`);
		}
		this.db.exec(SCHEMA);
		this.db.pragma(`user_version = ${SCHEMA_VERSION}`);
		const db = this.db;
		this.statements = {
			scene: db.prepare("SELECT sha256, format, bytes, claimed_at FROM scenes WHERE sha256 = ?"),
			claimScene: db.prepare("INSERT INTO scenes (sha256, format, bytes, claimed_at) VALUES (@sha256, @format, @bytes, @claimedAt) ON CONFLICT(sha256) DO UPDATE SET claimed_at = excluded.claimed_at"),
			sceneExists: db.prepare("SELECT 1 AS one FROM scenes WHERE sha256 = ?"),
			shotExists: db.prepare("SELECT 1 AS one FROM shots WHERE id = ?"),
			insertShot: db.prepare("INSERT INTO shots (id, document, scene_sha256, delete_token_sha256, created_at) VALUES (@id, @document, @sceneSha256, @deleteTokenDigest, @createdAt)"),
			shot: db.prepare("SELECT id, document, scene_sha256, delete_token_sha256, created_at FROM shots WHERE id = ?"),
			deleteShot: db.prepare("DELETE FROM shots WHERE id = ?"),
			unusedScenes: db.prepare("SELECT sha256 FROM scenes WHERE claimed_at < ? AND NOT EXISTS (SELECT 1 FROM shots WHERE scene_sha256 = scenes.sha256)"),
			forgetScene: db.prepare("DELETE FROM scenes WHERE sha256 = ? AND claimed_at < ? AND NOT EXISTS (SELECT 1 FROM shots WHERE scene_sha256 = scenes.sha256)"),
			counts: db.prepare("SELECT (SELECT count(*) FROM shots) AS shots, (SELECT count(*) FROM scenes) AS scenes, (SELECT sum(bytes) FROM scenes) AS sceneBytes")
		};
	}
	async scene(sha256) {
		const row = this.statements.scene.get(sha256);
		return row && {
			sha256: row.sha256,
			format: row.format,
			bytes: row.bytes,
			claimedAt: row.claimed_at
		};
	}
	async claimScene(scene) {
		this.statements.claimScene.run(scene);
	}
	async insertShot(shot) {
		const { statements } = this;
		return this.db.transaction(() => {
			if (shot.sceneSha256 !== null && !statements.sceneExists.get(shot.sceneSha256)) return "scene-missing";
			if (statements.shotExists.get(shot.id)) return "id-taken";
			statements.insertShot.run(shot);
			return "ok";
		}).immediate();
	}
	async shot(id) {
		const row = this.statements.shot.get(id);
		return row && {
			id: row.id,
			document: row.document,
			sceneSha256: row.scene_sha256,
			deleteTokenDigest: row.delete_token_sha256,
			createdAt: row.created_at
		};
	}
	async deleteShot(id) {
		return this.statements.deleteShot.run(id).changes > 0;
	}
	async unusedScenes(before) {
		return this.statements.unusedScenes.all(before).map((r) => r.sha256);
	}
	async forgetScene(sha256, before) {
		return this.statements.forgetScene.run(sha256, before).changes > 0;
	}
	async counts() {
		const row = this.statements.counts.get();
		return {
			shots: row.shots,
			scenes: row.scenes,
			sceneBytes: row.sceneBytes ?? 0
		};
	}
	async close() {
		if (this.db.open) this.db.close();
	}
};
// web/server/staticFiles.ts
/**
* Serves the built editor (vite's dist/): files by path with their content type, index.html
* for `/` and for shot links `/s/<id>` (the editor then loads the shot). A request path can
* only name a file inside the folder: segments are decoded one by one and any `..`, `.`-file,
* backslash, NUL or encoded slash is refused before the file system is touched.
*/
var CONTENT_TYPES = {
	".html": "text/html; charset=utf-8",
	".js": "text/javascript; charset=utf-8",
	".mjs": "text/javascript; charset=utf-8",
	".css": "text/css; charset=utf-8",
	".json": "application/json; charset=utf-8",
	".map": "application/json; charset=utf-8",
	".wasm": "application/wasm",
	".svg": "image/svg+xml",
	".png": "image/png",
	".jpg": "image/jpeg",
	".webp": "image/webp",
	".ico": "image/x-icon",
	".txt": "text/plain; charset=utf-8",
	".glb": "model/gltf-binary",
	".woff2": "font/woff2"
};
/** vite puts content-hashed bundles here: cacheable forever. */
var IMMUTABLE_PREFIX = "/assets/";
var StaticFiles = class {
	root;
	shotExists;
	constructor(root, shotExists) {
		this.root = root;
		this.shotExists = shotExists;
	}
	async handle(req, res, path) {
		if (req.method !== "GET" && req.method !== "HEAD") throw new Problem(405, "method-not-allowed", `${req.method} is not allowed here; use GET.`, {}, { Allow: "GET, HEAD" });
		const shot = /^\/s\/([^/]+)\/?$/.exec(path);
		if (path === "/" || path === "/index.html") return this.sendIndex(req, res, 200);
		if (shot) {
			const id = shot[1];
			return this.sendIndex(req, res, SHOT_ID_PATTERN.test(id) && await this.shotExists(id) ? 200 : 404);
		}
		const relative = safeRelativePath(path);
		if (!relative) throw new Problem(404, "not-found", "Not found.");
		await this.sendFile(req, res, relative, 200, path.startsWith(IMMUTABLE_PREFIX) ? "public, max-age=31536000, immutable" : "no-cache");
	}
	async sendIndex(req, res, status) {
		await this.sendFile(req, res, ["index.html"], status, "no-cache");
	}
	async sendFile(req, res, segments, status, cache) {
		if (!this.root) throw notBuilt();
		const file = join(this.root, ...segments);
		const info = await stat(file).catch(() => null);
		if (!info?.isFile()) {
			if (segments.length === 1 && segments[0] === "index.html") throw notBuilt();
			throw new Problem(404, "not-found", "Not found.");
		}
		res.writeHead(status, {
			...SECURITY_HEADERS,
			"Content-Type": CONTENT_TYPES[extname(file).toLowerCase()] ?? "application/octet-stream",
			"Content-Length": String(info.size),
			"Cache-Control": cache
		});
		if (req.method === "HEAD") return void res.end();
		await new Promise((resolve, reject) => {
			const stream = createReadStream(file);
			stream.on("error", reject);
			res.on("close", resolve);
			stream.pipe(res);
		});
	}
};
/** The decoded segments of a URL path when every one is a plain file or folder name; null otherwise. */
function safeRelativePath(path) {
	const segments = [];
	for (const raw of path.split("/").slice(1)) {
		let segment;
		try {
			segment = decodeURIComponent(raw);
		} catch {
			return null;
		}
		if (segment === "" || segment.startsWith(".") || /[/\\\0:]/.test(segment)) return null;
		segments.push(segment);
	}
	return segments.length > 0 ? segments : null;
}
function notBuilt() {
	return new Problem(503, "editor-not-built", "The editor is not built. Start the server with npm run serve, which builds it first.");
}
// web/server/server.ts
/**
* The share server: one HTTP server on one port serving the built editor (staticFiles.ts) and
* the share API (api.ts) over the embedded storage (SQLite index + content-addressed files).
*/
/** A slow upload of the largest scene must still finish; a stalled one is dropped. */
var REQUEST_TIMEOUT_MS = 18e5;
var HEADERS_TIMEOUT_MS = 3e4;
async function startShareServer(config, log = () => void 0) {
	await mkdir(config.dataDir, { recursive: true });
	const blobs = await FileSceneBlobs.create(config.dataDir);
	const index = new SqliteShotIndex(config.dataDir);
	const service = new ShotService(blobs, index, config.limits, config.sceneGraceMs);
	try {
		await service.collect();
	} catch (error) {
		await index.close();
		throw error;
	}
	const api = new ShareApi(service, config.limits);
	const files = new StaticFiles(config.staticDir, async (id) => await index.shot(id) !== void 0);
	const handle = async (req, res) => {
		try {
			const path = new URL(req.url ?? "/", "http://localhost").pathname;
			if (path === "/api" || path.startsWith("/api/")) await api.handle(req, res, path, clientAddress(req, config.trustProxy));
			else await files.handle(req, res, path);
		} catch (error) {
			const problem = error instanceof Problem ? error : new Problem(500, "internal", "The share server failed on this request; nothing was changed. Its log has the details.");
			if (!(error instanceof Problem)) log(`error: ${req.method} ${req.url}: ${error instanceof Error ? error.stack ?? error.message : String(error)}`);
			if (res.headersSent) res.destroy();
			else sendProblem(res, problem, !req.complete);
		}
	};
	const server = createServer({
		requestTimeout: REQUEST_TIMEOUT_MS,
		headersTimeout: HEADERS_TIMEOUT_MS
	}, (req, res) => void handle(req, res));
	await new Promise((resolve, reject) => {
		server.once("error", reject);
		server.listen(config.port, config.host, () => {
			server.off("error", reject);
			resolve();
		});
	}).catch(async (error) => {
		await index.close();
		if (error.code === "EADDRINUSE") throw new Error(`Port ${config.port} on ${config.host} is already in use; pick another with --port.`);
		throw error;
	});
	const collector = setInterval(() => {
		service.collect().catch((error) => log(`error: collecting unused scenes: ${error instanceof Error ? error.message : String(error)}`));
	}, config.collectEveryMs);
	collector.unref();
	const { port } = server.address();
	const shownHost = config.host === "0.0.0.0" || config.host === "::" ? "127.0.0.1" : config.host;
	let closed = null;
	return {
		url: `http://${shownHost.includes(":") ? `[${shownHost}]` : shownHost}:${port}`,
		port,
		service,
		close: () => closed ??= (async () => {
			clearInterval(collector);
			await new Promise((resolve) => {
				server.close(() => resolve());
				server.closeAllConnections();
			});
			await index.close();
		})()
	};
}
// cli/serve.ts
/**
* Node entry of the share server (bundled by cli/build.mjs into cli/dist-server/serve.mjs and
* started by cli/serve.mjs, after `npm run serve` has built the editor into dist/). Runs until
* SIGINT/SIGTERM, then closes the server and the database cleanly.
*/
/** The checkout, relative to the bundle in cli/dist-server/. */
var ROOT = fileURLToPath(new URL("../..", import.meta.url));
/** Resolves with the exit code: 0 after a clean shutdown, 1 when the server cannot start, 2 for bad options. */
async function main(argv) {
	const parsed = parseServeArgs(argv, ROOT, process.cwd());
	if (parsed.kind === "help") {
		console.log(USAGE);
		return 0;
	}
	if (parsed.kind === "error") {
		console.error(`error: ${parsed.message}\n\n${USAGE}`);
		return 2;
	}
	const { config } = parsed;
	if (config.staticDir && !existsSync(join(config.staticDir, "index.html"))) console.error(`warning: the editor is not built (${join(config.staticDir, "index.html")} is missing); only the API is served. Use npm run serve, which builds it first.`);
	let server;
	try {
		server = await startShareServer(config, (line) => console.error(line));
	} catch (error) {
		console.error(`error: the share server cannot start: ${error instanceof Error ? error.message : String(error)}`);
		return 1;
	}
	const counts = await server.service.index.counts();
	const { limits } = config;
	console.log(`OptFlowCam editor with Publish: ${server.url}/`);
	console.log(`  data: ${config.dataDir} (${counts.shots} shots, ${counts.scenes} scenes, ${formatBytes(counts.sceneBytes)})`);
	console.log(`  limits: scenes up to ${formatBytes(limits.maxSceneBytes)}, documents up to ${formatBytes(limits.maxDocumentBytes)}, ${limits.publish.perHour} publishes per client and hour`);
	if (config.host === "127.0.0.1" || config.host === "localhost") console.log("  only this machine can connect; use --host 0.0.0.0 to serve a team");
	const running = server;
	return new Promise((resolve) => {
		const stop = (signal) => {
			console.log(`${signal}: closing the share server…`);
			running.close().then(() => resolve(0));
		};
		process.once("SIGINT", () => stop("SIGINT"));
		process.once("SIGTERM", () => stop("SIGTERM"));
	});
}
export { main };
