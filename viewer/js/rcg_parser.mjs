// Incremental parser for RoboCup Soccer Simulation 2D game logs (.rcg).
//
// Reads the text formats written by rcssserver (ULG4, ULG5, ULG6) and the JSON
// log (game_log_version -1: a "JSON" header line in 18.x, a JSON array with one
// element per line since 19.0). Plain JavaScript with no environment
// dependencies, so the same module runs in the page's Web Worker and in Node.
//
// Feed text with push() in chunks of any size, call finish() at the end. Show
// lines become frames, indexed by line order: several shows can share one time
// while the clock is stopped (goal_l, offside, ...), so frame.stopped counts the
// repeats of frame.time. Play mode and team/score lines apply to the frames that
// follow them. Unknown lines are skipped and counted; a malformed line is
// recorded with its line number and the load goes on.

export const PLAYMODES = [
  '', 'before_kick_off', 'time_over', 'play_on', 'kick_off_l', 'kick_off_r',
  'kick_in_l', 'kick_in_r', 'free_kick_l', 'free_kick_r', 'corner_kick_l',
  'corner_kick_r', 'goal_kick_l', 'goal_kick_r', 'goal_l', 'goal_r', 'drop_ball',
  'offside_l', 'offside_r', 'penalty_kick_l', 'penalty_kick_r', 'first_half_over',
  'pause', 'human_judge', 'foul_charge_l', 'foul_charge_r', 'foul_push_l',
  'foul_push_r', 'foul_multiple_attack_l', 'foul_multiple_attack_r', 'foul_ballout_l',
  'foul_ballout_r', 'back_pass_l', 'back_pass_r', 'free_kick_fault_l',
  'free_kick_fault_r', 'catch_fault_l', 'catch_fault_r', 'indirect_free_kick_l',
  'indirect_free_kick_r', 'penalty_setup_l', 'penalty_setup_r', 'penalty_ready_l',
  'penalty_ready_r', 'penalty_taken_l', 'penalty_taken_r', 'penalty_miss_l',
  'penalty_miss_r', 'penalty_score_l', 'penalty_score_r', 'illegal_defense_l',
  'illegal_defense_r',
];

// Player state bits (rcssserver types.h PlayerState).
export const STATE = Object.freeze({
  STAND: 0x1, KICK: 0x2, KICK_FAULT: 0x4, GOALIE: 0x8, CATCH: 0x10, CATCH_FAULT: 0x20,
  BALL_TO_PLAYER: 0x40, PLAYER_TO_BALL: 0x80, DISCARD: 0x100, LOST: 0x200,
  BALL_COLLIDE: 0x400, PLAYER_COLLIDE: 0x800, TACKLE: 0x1000, TACKLE_FAULT: 0x2000,
  BACK_PASS: 0x4000, FREE_KICK_FAULT: 0x8000, POST_COLLIDE: 0x10000,
  FOUL_CHARGED: 0x20000, YELLOW_CARD: 0x40000, RED_CARD: 0x80000,
  ILLEGAL_DEFENSE: 0x100000,
});

// Counter names in the order of a show line's (c ...) list.
export const COUNTER_NAMES = [
  'kick', 'dash', 'turn', 'catch', 'move', 'turn_neck', 'change_view', 'say',
  'tackle', 'pointto', 'attentionto', 'change_focus',
];

const MAX_ERRORS_KEPT = 200;

function emptyTeams() {
  return {
    l: { name: '', score: 0, penScore: 0, penMiss: 0 },
    r: { name: '', score: 0, penScore: 0, penMiss: 0 },
  };
}

// Splits one S-expression into nested arrays of atom strings. Quoted strings
// stay one atom (with their quotes). Throws on unbalanced parentheses.
export function parseSexpr(text, from = 0) {
  const root = [];
  const stack = [root];
  let cur = root;
  let i = from;
  const n = text.length;
  while (i < n) {
    const c = text.charCodeAt(i);
    if (c === 40) { // (
      const list = [];
      cur.push(list);
      stack.push(list);
      cur = list;
      i++;
    } else if (c === 41) { // )
      if (stack.length === 1) throw new Error(`unbalanced ')' at column ${i + 1}`);
      stack.pop();
      cur = stack[stack.length - 1];
      i++;
    } else if (c === 32 || c === 9 || c === 13 || c === 10) {
      i++;
    } else if (c === 34) { // "
      let j = i + 1;
      while (j < n) {
        const d = text.charCodeAt(j);
        if (d === 92) j += 2;
        else if (d === 34) break;
        else j++;
      }
      if (j >= n) throw new Error(`unterminated string at column ${i + 1}`);
      cur.push(text.slice(i, j + 1));
      i = j + 1;
    } else {
      let j = i + 1;
      while (j < n) {
        const d = text.charCodeAt(j);
        if (d === 40 || d === 41 || d === 32 || d === 9 || d === 13 || d === 10) break;
        j++;
      }
      cur.push(text.slice(i, j));
      i = j;
    }
  }
  if (stack.length !== 1) throw new Error(`${stack.length - 1} unclosed '('`);
  return root;
}

function num(atom, what) {
  const v = Number(atom);
  if (atom === undefined || Number.isNaN(v)) throw new Error(`bad number for ${what}: ${atom}`);
  return v;
}

function unquote(atom) {
  if (atom.length >= 2 && atom[0] === '"' && atom[atom.length - 1] === '"') {
    return atom.slice(1, -1).replace(/\\(.)/g, '$1');
  }
  return atom;
}

function paramValue(atom) {
  if (atom[0] === '"') return unquote(atom);
  const v = Number(atom);
  return Number.isNaN(v) ? atom : v;
}

// (server_param (name value)...) -> { name: value }
export function parseParamList(text) {
  const out = {};
  const re = /\((\w+) ("(?:[^"\\]|\\.)*"|[^()\s]+)\)/g;
  let m;
  while ((m = re.exec(text)) !== null) out[m[1]] = paramValue(m[2]);
  return out;
}

// One player of a text show line: ((l 1) TYPE STATE X Y VX VY BODY NECK [PX PY]
// (v h 120) [(fp D DIR)] (s STA EFF REC [CAP]) [(f SIDE UNUM)] (c ...)).
function playerFromSexpr(p) {
  const id = p[0];
  if (!Array.isArray(id) || id.length < 2) throw new Error('player without (side unum)');
  const side = id[0];
  if (side !== 'l' && side !== 'r') throw new Error(`bad side ${side}`);
  const unum = num(id[1], 'unum');
  const what = `${side} ${unum}`;
  const pl = {
    side, unum,
    type: num(p[1], `${what} type`),
    state: num(p[2], `${what} state`),
    x: num(p[3], `${what} x`), y: num(p[4], `${what} y`),
    vx: num(p[5], `${what} vx`), vy: num(p[6], `${what} vy`),
    body: num(p[7], `${what} body`), neck: num(p[8], `${what} neck`),
    px: null, py: null,
    viewQuality: 'h', viewWidth: 90,
    focusDist: null, focusDir: null,
    stamina: null, effort: null, recovery: null, capacity: null,
    focusSide: null, focusUnum: null,
    counts: null,
  };
  let k = 9;
  if (k + 1 < p.length && !Array.isArray(p[k]) && !Array.isArray(p[k + 1])) {
    pl.px = num(p[k], `${what} arm x`);
    pl.py = num(p[k + 1], `${what} arm y`);
    k += 2;
  }
  for (; k < p.length; k++) {
    const sub = p[k];
    if (!Array.isArray(sub)) throw new Error(`${what}: unexpected atom ${sub}`);
    switch (sub[0]) {
      case 'v':
        pl.viewQuality = sub[1];
        pl.viewWidth = num(sub[2], `${what} view width`);
        break;
      case 'fp':
        pl.focusDist = num(sub[1], `${what} focus dist`);
        pl.focusDir = num(sub[2], `${what} focus dir`);
        break;
      case 's':
        pl.stamina = num(sub[1], `${what} stamina`);
        pl.effort = num(sub[2], `${what} effort`);
        pl.recovery = num(sub[3], `${what} recovery`);
        if (sub.length > 4) pl.capacity = num(sub[4], `${what} capacity`);
        break;
      case 'f':
        pl.focusSide = sub[1];
        pl.focusUnum = num(sub[2], `${what} attention unum`);
        break;
      case 'c':
        pl.counts = sub.slice(1).map((a) => num(a, `${what} count`));
        break;
      default:
        break; // future additions are ignored, not fatal
    }
  }
  return pl;
}

function ballFromSexpr(b) {
  return {
    x: num(b[1], 'ball x'), y: num(b[2], 'ball y'),
    vx: b.length > 3 ? num(b[3], 'ball vx') : 0,
    vy: b.length > 4 ? num(b[4], 'ball vy') : 0,
  };
}

function teamsFromAtoms(a, what) {
  // LNAME RNAME LSCORE RSCORE [LPS LPM RPS RPM]
  if (a.length < 4) throw new Error(`${what}: expected names and scores`);
  const t = emptyTeams();
  t.l.name = unquote(a[0]);
  t.r.name = unquote(a[1]);
  t.l.score = num(a[2], 'left score');
  t.r.score = num(a[3], 'right score');
  if (a.length >= 8) {
    t.l.penScore = num(a[4], 'left penalty score');
    t.l.penMiss = num(a[5], 'left penalty miss');
    t.r.penScore = num(a[6], 'right penalty score');
    t.r.penMiss = num(a[7], 'right penalty miss');
  }
  return t;
}

function playerFromJson(o) {
  const counts = COUNTER_NAMES.map((k) => o[k]);
  while (counts.length && counts[counts.length - 1] === undefined) counts.pop();
  const state = typeof o.state === 'string' ? Number(o.state) : o.state;
  return {
    side: o.side, unum: o.unum, type: o.type ?? 0, state: state ?? 0,
    x: o.x, y: o.y, vx: o.vx ?? 0, vy: o.vy ?? 0, body: o.body ?? 0, neck: o.neck ?? 0,
    px: o.px ?? null, py: o.py ?? null,
    viewQuality: o.vq ?? 'h', viewWidth: o.vw ?? 90,
    focusDist: o.fdist ?? o.focus_dist ?? null, focusDir: o.fdir ?? o.focus_dir ?? null,
    stamina: o.stamina ?? null, effort: o.effort ?? null, recovery: o.recovery ?? null,
    capacity: o.capacity ?? null,
    focusSide: o.fside ?? null, focusUnum: o.fnum ?? null,
    counts: counts.length ? counts.map((v) => v ?? 0) : null,
  };
}

function teamsFromJson(o) {
  const t = emptyTeams();
  for (const s of ['l', 'r']) {
    const src = o[s];
    if (!src) continue;
    t[s].name = src.name ?? 'null';
    t[s].score = src.score ?? 0;
    t[s].penScore = src.pen_score ?? 0;
    t[s].penMiss = src.pen_miss ?? 0;
  }
  return t;
}

export class RcgParser {
  constructor() {
    this.format = null;         // 'ULG4' | 'ULG5' | 'ULG6' | 'JSON'
    this.version = null;        // JSON logs: {"version": ...}
    this.serverParam = {};
    this.playerParam = {};
    this.playerTypes = [];
    this.frames = [];
    this.messages = [];         // { frame, time, board, text, line }
    this.stats = {
      lines: 0, showLines: 0, unknownLines: 0, unknownKinds: {},
      errorCount: 0, errors: [], // errors: { line, message } (first MAX_ERRORS_KEPT)
    };
    this.mode = '';
    this.teams = emptyTeams();
    this.m_pending = '';
    this.m_lineNo = 0;
    this.m_drained = 0;
    this.m_drainedMsgs = 0;
    this.m_last = null;
    this.m_fatal = false;
  }

  push(text) {
    if (this.m_fatal) return;
    const data = this.m_pending + text;
    let start = 0;
    for (;;) {
      const nl = data.indexOf('\n', start);
      if (nl < 0) break;
      this.m_line(data, start, nl);
      start = nl + 1;
      if (this.m_fatal) return;
    }
    this.m_pending = data.slice(start);
  }

  finish() {
    if (this.m_pending.length) {
      const data = this.m_pending;
      this.m_pending = '';
      this.m_line(data, 0, data.length);
    }
    if (this.format === null && !this.m_fatal) this.m_error(0, 'empty log');
    return this;
  }

  // Frames and messages added since the previous call (for a worker's batches).
  // With release, the parser lets go of the frames it hands over, so that a
  // worker does not hold a second copy of a whole game.
  drain({ release = false } = {}) {
    const frames = this.frames.slice(this.m_drained);
    const messages = this.messages.slice(this.m_drainedMsgs);
    if (release) {
      this.frames.length = 0;
      this.m_drained = 0;
    } else {
      this.m_drained = this.frames.length;
    }
    this.m_drainedMsgs = this.messages.length;
    return { frames, messages };
  }

  header() {
    return {
      format: this.format, version: this.version, serverParam: this.serverParam,
      playerParam: this.playerParam, playerTypes: this.playerTypes,
    };
  }

  m_error(lineNo, message) {
    this.stats.errorCount++;
    if (this.stats.errors.length < MAX_ERRORS_KEPT) this.stats.errors.push({ line: lineNo, message });
  }

  m_unknown(kind) {
    this.stats.unknownLines++;
    this.stats.unknownKinds[kind] = (this.stats.unknownKinds[kind] || 0) + 1;
  }

  m_line(data, start, end) {
    const lineNo = ++this.m_lineNo;
    this.stats.lines = lineNo;
    let line = data.slice(start, end);
    if (line.charCodeAt(line.length - 1) === 13) line = line.slice(0, -1);
    if (lineNo === 1 && line.charCodeAt(0) === 0xfeff) line = line.slice(1);
    if (this.format === null) {
      this.m_header(line.trim(), lineNo);
      return;
    }
    if (line.trim() === '') return;
    try {
      if (this.format === 'JSON') this.m_jsonLine(line, lineNo);
      else this.m_textLine(line, lineNo);
    } catch (e) {
      this.m_error(lineNo, e.message);
    }
  }

  m_header(line, lineNo) {
    const m = /^ULG(\d+)$/.exec(line);
    if (m) {
      const v = Number(m[1]);
      if (v < 4) {
        this.m_error(lineNo, `ULG${v} is a binary log format; only ULG4/5/6 text and JSON logs are supported`);
        this.m_fatal = true;
        return;
      }
      this.format = `ULG${v}`;
      return;
    }
    if (line === '[' || line === 'JSON') {
      this.format = 'JSON';
      return;
    }
    if (line.startsWith('[{') || line.startsWith('{')) {
      this.format = 'JSON';
      try {
        this.m_jsonLine(line.startsWith('[') ? line.slice(1) : line, lineNo);
      } catch (e) {
        this.m_error(lineNo, e.message);
      }
      return;
    }
    if (line.startsWith('(')) {
      // Headerless text log: accept it but say so.
      this.m_error(lineNo, 'no ULG header; reading as ULG6 text');
      this.format = 'ULG6';
      this.m_textLine(line, lineNo);
      return;
    }
    if (line === '') return; // leading blank lines
    this.m_error(lineNo, `not an rcg game log (first line: ${line.slice(0, 40)})`);
    this.m_fatal = true;
  }

  m_textLine(line, lineNo) {
    if (line.charCodeAt(0) !== 40) { this.m_unknown('non-list'); return; }
    const sp = line.indexOf(' ');
    const tag = line.slice(1, sp < 0 ? line.length - 1 : sp);
    switch (tag) {
      case 'show': this.m_textShow(line, lineNo); break;
      case 'playmode': {
        const m = /^\(playmode (-?\d+) (\w+)\)\s*$/.exec(line);
        if (!m) throw new Error('malformed playmode line');
        this.mode = m[2];
        break;
      }
      case 'team': {
        const a = parseSexpr(line)[0];
        if (!a || a.length < 6) throw new Error('malformed team line');
        this.teams = teamsFromAtoms(a.slice(2), 'team');
        break;
      }
      case 'msg': {
        const m = /^\(msg (-?\d+) (-?\d+) "(.*)"\)\s*$/.exec(line);
        if (!m) throw new Error('malformed msg line');
        this.messages.push({
          frame: this.stats.showLines, time: Number(m[1]), board: Number(m[2]),
          text: m[3].replace(/\\(.)/g, '$1'), line: lineNo,
        });
        break;
      }
      case 'server_param': this.serverParam = parseParamList(line); break;
      case 'player_param': this.playerParam = parseParamList(line); break;
      case 'player_type': {
        const t = parseParamList(line);
        if (typeof t.id === 'number') this.playerTypes[t.id] = t;
        else throw new Error('player_type without id');
        break;
      }
      default: this.m_unknown(tag);
    }
  }

  m_textShow(line, lineNo) {
    const s = parseSexpr(line)[0];
    if (!Array.isArray(s) || s.length < 3) throw new Error('malformed show line');
    const time = num(s[1], 'show time');
    let ball = null;
    const players = [];
    for (let k = 2; k < s.length; k++) {
      const item = s[k];
      if (!Array.isArray(item)) throw new Error(`show: unexpected atom ${item}`);
      const head = item[0];
      if (Array.isArray(head)) {
        if (head[0] === 'b') ball = ballFromSexpr(item);
        else players.push(playerFromSexpr(item));
      } else if (head === 'pm') {
        // monitor-protocol show (a recorded monitor stream): mode by enum id
        const id = num(item[1], 'pm');
        this.mode = PLAYMODES[id] ?? `mode_${id}`;
      } else if (head === 'tm') {
        this.teams = teamsFromAtoms(item.slice(1), 'tm');
      }
    }
    if (!ball) throw new Error('show without ball');
    this.m_addFrame(time, ball, players, lineNo);
  }

  m_addFrame(time, ball, players, lineNo) {
    const prev = this.m_last;
    const stopped = prev && prev.time === time ? prev.stopped + 1 : 0;
    const frame = {
      index: this.stats.showLines, time, stopped, line: lineNo,
      mode: this.mode, teams: this.teams, ball, players,
    };
    this.frames.push(frame);
    this.m_last = frame;
    this.stats.showLines++;
  }

  m_jsonLine(line, lineNo) {
    let t = line.trim();
    if (t === '[' || t === ']' || t === ',') return;
    if (t.endsWith(',')) t = t.slice(0, -1);
    if (t.endsWith(']') && !t.endsWith(']]') && t.startsWith('{')) {
      // last element followed by the closing bracket on the same line
      const u = t.slice(0, -1).trimEnd();
      if (u.endsWith('}')) t = u;
    }
    const obj = JSON.parse(t);
    if (obj === null || typeof obj !== 'object' || Array.isArray(obj)) {
      throw new Error('JSON element is not an object');
    }
    for (const key of Object.keys(obj)) this.m_jsonElement(key, obj[key], lineNo);
  }

  m_jsonElement(key, v, lineNo) {
    switch (key) {
      case 'version': this.version = v; break;
      case 'timestamp': break;
      case 'server_param': this.serverParam = v; break;
      case 'player_param': this.playerParam = v; break;
      case 'player_type': if (v && typeof v.id === 'number') this.playerTypes[v.id] = v; break;
      case 'playmode': this.mode = v.mode; break;
      case 'team': this.teams = teamsFromJson(v); break;
      case 'msg':
        this.messages.push({
          frame: this.stats.showLines, time: v.time, board: v.board,
          text: String(v.message ?? ''), line: lineNo,
        });
        break;
      case 'show': {
        if (!v || !v.ball || !Array.isArray(v.players)) throw new Error('malformed show element');
        if (typeof v.time !== 'number') throw new Error('show element without time');
        const b = v.ball;
        const ball = { x: b.x, y: b.y, vx: b.vx ?? 0, vy: b.vy ?? 0 };
        if (typeof v.mode === 'string') this.mode = v.mode;
        if (v.team) this.teams = teamsFromJson(v.team);
        this.m_addFrame(v.time, ball, v.players.map(playerFromJson), lineNo);
        break;
      }
      default: this.m_unknown(key);
    }
  }
}

// Parses a whole log held in one string.
export function parseRcgText(text) {
  const p = new RcgParser();
  p.push(text);
  return p.finish();
}
