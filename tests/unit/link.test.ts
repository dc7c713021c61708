// Share links without the core: a pinned version-1 link keeps opening to the same design, the
// codec round-trips every key, and broken or hostile links (10 000 random mutations, hand-made
// ones) always give a message: nothing thrown. (How long a decode takes is a figure of
// `hedgehog bench`, web/cli/link-bench.ts, on the same mutations.)
import { describe, expect, it } from 'vitest';

import type { Design, HistoryEntry } from '../../web/design/types.js';
import { decodeLink, encodeLink, linkFromFragment, linkUrl } from '../../web/share/link.js';
import { originFingerprint } from '../../web/design/presets.js';
import { toBase64Url } from '../../web/share/base64url.js';
import { parseDesign } from '../../web/design/validate.js';
import { deflateSync } from 'fflate';

import { mutatedLinks } from '../../web/cli/link-bench.js';

import { smallDesign } from '../support/small-design.js';
import { diag } from '../support/matrix.js';

/** The small design (tests/support/small-design.ts) with wind, drag and four edits. */
function goldenDesign(): Design {
  return smallDesign({
    name: 'golden leaf',
    air: { density: 1.2, wind: [0.5, 0, 0], rotationalDrag: [1e-7, 2e-7, 1e-7] },
    history: [
      { field: 'force', op: 'scale', indices: [1, 4, 7], weights: [1, 0.8765, 0.25], factor: 1.6 },
      { field: 'torque', op: 'rotate', indices: [0, 2], axis: [0, 0, 1], angle: 0.7, lambda: 2 },
      { field: 'force', op: 'set', indices: [11, 3], weights: [0.1 + 0.2, 1], vector: [1, 2, 3] },
      { field: 'force', op: 'reset', indices: [5], note: 'an unknown key is kept' },
    ],
    comment: { kept: [1, 'two'] },
  });
}

/**
 * Version 1 pinned: this exact text must keep opening to goldenDesign() in every later
 * Hedgehog. (If the compressor changes, encode may give other bytes; decode must not change.)
 */
const GOLDEN =
  'h1.dVNdb6MwEPwrkZ9NZKD5OJ7vN9wL4sEFh1gxNmdDclWU_36zxjRt1SYS2LvrmdlZc2edCrq3rLqzk_ODnFjFzqr' +
  'r1dn1WcpxdlU-aIeqnDMrB4Wi3plO2Y1R8oSCTvVeIYx8kMNoVMC64MzI4bWTrBLbHWevrnsjokEGpMVWiJIzbZWfN' +
  'ErqmiL4FVxw0fAazyVQrts1UDQNZ4MKZ1bZ2ZgHZ1J7QoaioCeQ5FuQ37TtgEvcEZF5N8kJfUjz28seqVxlB17Qg1Y' +
  'NgHovrxEBfNmv7TGPB7XV0GiIYnRgiF6gIipjzmtlF-QYpX-O-FUZ165giwJp-9lI_-drBsxBD7GF2SckONZhHNQzb' +
  'D2N8GwvSKGbqS-BMxhZC9fvWE7O_53TGoJ6vc6UChZv0cviYLEjP7EqeJYSn8LlEsYgPoVfljCaTmE0tNKm6b1TPE-' +
  'tJCvLh0wZp_n8Jd6V-ENlov7mxHsledi6YcAoqPOLGvGu4dx0c6x5IHvWAXLJ9BrOaGXgYnIIno3YhFYa2pxki0q6R' +
  'vsHB0bJSyjJiYkfD_sdL3YC44wBJJ5oyY4EF-8b7dbPAJdS_tMYZBw73RFcCDBiyAcQCU43-0dxaoqf4iINqgqoInk' +
  '5z47RqK_uvIDiZzyvFkTroLGCks1sL9bd7Oai3jY64AULQQBvm8d_';

/**
 * The same design as encoded since the contact keys (sim.contact, sim.friction,
 * sim.restitution: every design carries them): GOLDEN, the first pinned text, must still open
 * to it (below); this is what encode gives now.
 */
const GOLDEN_CONTACT =
  'h1.dVPbbqMwEP2VyM9OxKW5LM_7DfuCeHDBECvGZm2TbBXl3_eMMU1btSCBPTOeM3PO-M466dVgWHVnvXWjCKxiZ9k' +
  'N8myHbfJxdpXOK4uonDMjRomgwepOmo2WokdAJwcnYYbfi3HS0mNdcKbF-NoJVmW7PWevtnsjoFF4uLNdlpWcKSNdU' +
  'Aipa7LgKXjGs4bX-C6Gct2uhqJpOBulP7PKzFo_OBPKUWZU5FUASL4D-E2ZDnkJO2ZkzgYR0IfQv50Y4Mrl9sgL-tC' +
  'qQaLBiWvMALztr90pjweVUahRE8RkgRC5QESsjFmnpFkyRyu9OexXqW27JlsqEGaYtXB_vnqA7NUYW5hdygTGOshBP' +
  'YPWfgJnh4wqtDP1hWVrAduSZD7YCTL0TrXL4Ui4kz6oMCcLMCBxC5XuWAbr_s5pjQYGtc4ABSxaoPeF8WJP_GNV8G1' +
  'yfDKXixnCfTK_LGaQlMwgYIVNar9DPE-tICvKB08Z1X8-CXcF_hCZoL858R5JnLd2HCEddX6RE_41mA43y5oHvGcFW' +
  'h2JVIMZJTVYTwyBs4lob4WmTQ8VLCYw3x0eHDlKXqKSnJD46XjY82KfQf5ogOOZLdGR0sX5pN16bTDE4p-C8HFMaKY' +
  'wQECEvEcAZZxuwo_FyRCv7lIaqipQFZWX8-0pEvWVnRdA_JwP0xQzGosaK1Symc3F2JvZXOTbRnn8QCEAwG3z-A8';

const withoutCoefficients = (d: Design) => ({
  ...d,
  force: { ...d.force, coefficients: null },
  torque: { ...d.torque, coefficients: null },
});

describe('a version-1 link', () => {
  it('is the pinned text for the small design', () => {
    expect(encodeLink(goldenDesign())).toBe(GOLDEN_CONTACT);
  });

  it('the text pinned with the contact keys opens to the same design', () => {
    const result = decodeLink(GOLDEN_CONTACT);
    if (!result.ok) throw new Error(result.message);
    expect(withoutCoefficients(result.content.design)).toEqual(withoutCoefficients(goldenDesign()));
  });

  it('the pinned text opens to the small design and its whole history', () => {
    const result = decodeLink(GOLDEN);
    if (!result.ok) throw new Error(result.message);
    const design = goldenDesign();
    expect(result.content.presetOrigin).toBeNull();
    expect(result.content.cursor).toBe(4);
    expect(withoutCoefficients(result.content.design)).toEqual(withoutCoefficients(design));
    expect(result.content.design.history).toEqual(design.history);
    expect(result.content.design.origin).toEqual(design.origin);
  });

  it('opens from a whole URL, a fragment or the bare text', () => {
    const link = encodeLink(goldenDesign(), { cursor: 2 });
    const url = linkUrl('https://example.org/app/?x=1#old', link);
    expect(url).toBe(`https://example.org/app/?x=1#d=${link}`);
    expect(linkFromFragment(new URL(url).hash)).toBe(link);
    for (const text of [url, `#d=${link}`, `d=${link}`, link, ` ${link}\n`]) {
      const result = decodeLink(text);
      expect(result.ok && result.content.cursor).toBe(2);
    }
  });

  it('weights that are not multiples of 1e-4 come back exactly', () => {
    const result = decodeLink(encodeLink(goldenDesign()));
    expect(result.ok && result.content.design.history[2].weights).toEqual([0.1 + 0.2, 1]);
  });
});

/** A design with params entries and every key added to version 1 since the first golden. */
function paramsDesign(): Design {
  return smallDesign({
    name: 'golden params',
    lambda: 0.25,
    body: {
      addedMass: {
        translational: diag(1e-4, 3e-4, 1e-4),
      },
      meshScale: 1.5,
    },
    air: {
      wind: [0.5, 0, 0],
      rotationalLift: [1e-3, 0, 2e-3],
      gust: { seed: 42, intensity: [0.4, 0.1], band: [0.1, 3] },
    },
    initial: { position: [0, 5, 0] },
    sim: { duration: 5, start: 2.5 },
    fit: { prior: 'smooth' },
    history: [
      {
        field: 'force',
        op: 'scale',
        indices: [1, 4, 7],
        weights: [1, 0.5, 0.25],
        factor: 1.6,
        lambda: 1,
      },
      {
        op: 'params',
        set: { 'initial.position': [0, 5, 0], 'air.wind': [0.5, 0, 0] },
        from: { 'initial.position': [0, 2, 0], 'air.wind': [0, 0, 0] },
      },
      {
        op: 'params',
        set: { lambda: 0.25, 'fit.prior': 'smooth' },
        from: { lambda: 1, 'fit.prior': 'paper' },
      },
      { field: 'torque', op: 'smooth', indices: [0, 2, 3], strength: 0.5, lambda: 0.25 },
    ],
  });
}

/** Pinned too (version 1 with params entries): it must keep opening to paramsDesign(). */
const GOLDEN_PARAMS =
  'h1.dVRLz9owEPwrlc8mygM-tZx7bE-VekE5GGKMJcdObYeqivjvHb8gUJpDHruzs7uz6yxk4E4KTfYLORs7Mk_25MIHw' +
  'S9GbLKPkiu3ThqgGko0GzlAwqiB608Ts2x0gAxcWA4HEI6Nk-IO7y0lio3HgZF9XbU7So5m-BNyjczBX1d13VEiNbdeA' +
  'nM4BAuulta07ukB92ToymcxtH1Pycjdhez1rBQlbBj48D3SLsRbpp1iHjUzdedtnllfOJvAaI1fRz0CVs_-ljL_ODEVG' +
  'q52MDBpQ2JI4qRHi03Vhn5_Sz2Aqa52iWKV4KtlIrj-cXyTZ0whlhwrxrMFQMwO5oU4zkG5hbRS-5IO6C2QDXBHllM2t' +
  'OtvKE1Yds0guvlSfQYpYFJLaI42FzIZkMTxAoFC4TVWcp0KKjXSQH7lypwKWSqcaTErZn--epDZyTGKMtvMBEUGNJFaI' +
  '-cJw_qoQ4VmDkXj1XlmgWijqGcZO56sNFCXuNEYfyHBYewJ0i949cb-mvM7qhay7HIApMEXFet2F4YY9KSb7Hgyd8mM7' +
  'Xsyb5MZ-5LN6LqkXa9W3Mx7VElSsqw8XVzhx5XzlsQrZE79JuKOjDO-SIeKgvgHNC-5gppZBMgyBfHitj7OY9CfnRAUd' +
  'vXjRg9YFywMnoGX7sKtxb2n0QDHkojuJ97xOJ28SNWbLcKhqF5OQBieNXEt3gZCgpfAFHb7fwHPfxjsTPVmYXLOdfcr4' +
  'MQmbklOUuTLIy76Ja7XH5rzlmsBB76xsrED_EnQw2m2LpB3t78';

/** GOLDEN_PARAMS as encoded since the contact keys (GOLDEN_PARAMS must still open). */
const GOLDEN_PARAMS_CONTACT =
  'h1.dVTNzpswEHyVymcHAUk-tTn32J4q9RJxcMAhlsCmtklVobx7Z_2TkDTNAcjueHZ3dmBhnXSq1-ywsLOxo_DswC6' +
  'y6-XF9JuU4-wqrVMGqIozLUYJUG-GTupPk7BidIB0srcSCSCcGKdBOjzXnA1iPHWCHcqi3nN2Mt0fqjUKh3xZlOWWM' +
  '6Wl9QqY45Ei-NW85GXDj7jGwDb_zYG6aTgbpbuwg56HgTPRdbL7HmgX5q3QbhAePYvhzls9s75wVsRojV-fehxY3Zt' +
  'brPyjFQMNXOwREMpSYUjilMeIVVHTvL-V7sBUFvtIsSrw1YqeUv8kvqkzthBaDh3jXgPQzw7hhTkpQbmDtEr7XA7oH' +
  'ZAVcCeRSlZ829zQWm_FNYH45kvxGaSAKa2gOcZc2GRAEtYLBBpF1lgldWwo98iJ_CoH02ay2LjQ_TwI-_M1g8pOjUG' +
  'U2SYmKNJhiDgaO09Y1kdJHZqZmsaj88ICUUMw1hq00JIjnTcTPHa2qo1EJCiz0nnl5xRBvbMKCk1WGWyDudEYf2GUM' +
  'LbFqhY8emN_zekZU_Yqe58A0ShZ9bLe09JJf75JiafwNobh1qfwLobhrxSGSrns2orByfdTuUiusspsg-Ufv1Q3F14' +
  'hU-k3J-7I4ImLgqSWlnXE8EoOUD-JAFkmEi-4-_H-0r6wDBK2Kj5u_Ah7wWC4Ey_f06XGteEhgMQSie5fCCfDdpLxi' +
  'jeuw0tUvLwxtDxrgo3eHoQELwfjsdv_G3j-IsEzxRvDpJrr6VfASUzSslQky5dWnPWLXK8fQOet1D0SZGGoSBPgy4M' +
  'Z2tk6It_e_gI';

describe('a version-1 link with params entries and the newer keys', () => {
  it('is the pinned text', () => {
    expect(encodeLink(paramsDesign(), { cursor: 3 })).toBe(GOLDEN_PARAMS_CONTACT);
  });

  it('the pinned text opens to the design, its history and cursor', () => {
    const result = decodeLink(GOLDEN_PARAMS);
    if (!result.ok) throw new Error(result.message);
    const design = paramsDesign();
    expect(result.content.cursor).toBe(3);
    expect(withoutCoefficients(result.content.design)).toEqual(withoutCoefficients(design));
    expect(result.content.design.history).toEqual(design.history);
  });

  it('the first pinned link still opens with every newer key at its default', () => {
    const result = decodeLink(GOLDEN);
    if (!result.ok) throw new Error(result.message);
    expect(result.content.design.fit.prior).toBe('paper');
    expect(result.content.design.sim.start).toBe(0);
    expect(result.content.design.sim.contact).toBe('stop');
    expect(result.content.design.sim.friction).toBe(0.5);
    expect(result.content.design.air.gust.intensity).toEqual([0, 0]);
    expect(result.content.presetDefaulted).toEqual([]);
  });
});

/** A design as the editor makes it: preset origin named by fingerprint, 50 brush strokes. */
function presetLink(): string {
  let seed = 12345;
  const next = () => (seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 4294967296;
  const history: HistoryEntry[] = Array.from({ length: 50 }, (_, n) => {
    const first = Math.floor(next() * 480);
    const indices = Array.from({ length: 14 }, (_, i) => first + i);
    return {
      field: n % 3 ? 'force' : 'torque',
      op: 'scale',
      indices,
      weights: indices.map(() => Math.round(next() * 1e4) / 1e4 || 1),
      lambda: 1,
      factor: Math.round(next() * 2e6) / 1e6 + 0.1,
    };
  });
  const zeros = Array.from({ length: 961 }, () => [0, 0, 0]);
  const design = parseDesign({
    name: 'leaf',
    body: { mesh: 'preset:leaf' },
    origin: { force: zeros, torque: zeros },
    history,
  });
  return encodeLink(design, {
    presetOrigin: { name: 'leaf', fingerprint: originFingerprint(design.origin) },
  });
}

/** A link of an arbitrary payload (to build hostile links the encoder would never make). */
function rawLink(payload: string): string {
  return 'h1.' + toBase64Url(deflateSync(new TextEncoder().encode(payload)));
}

function expectRefused(text: unknown, pattern?: RegExp): string {
  const result = decodeLink(text);
  expect(result.ok).toBe(false);
  const message = result.ok ? '' : result.message;
  expect(message).toMatch(/^This link cannot be opened: /);
  if (pattern) expect(message).toMatch(pattern);
  return message;
}

describe('a bad link gives a message and no design', () => {
  const good = encodeLink(goldenDesign());
  const payload = (design: Record<string, unknown>, history: unknown[] = []) =>
    JSON.stringify({ design, history });

  it('refuses an unknown version, other prefixes and non-text', () => {
    expectRefused(good.replace(/^h1\./, 'h2.'), /version 2/);
    expectRefused('pako:' + good.slice(3), /not a Hedgehog design link/);
    expectRefused('', /not a Hedgehog/);
    expectRefused(42, /text of a link/);
    expectRefused(null);
    expectRefused('https://example.org/#x=1', /holds no design/);
  });

  it('refuses truncated, padded and non-base64url text', () => {
    expectRefused(good.slice(0, good.length - 7), /cut short|corrupt/);
    expectRefused(good.slice(0, 5));
    expectRefused('h1.', /corrupt/);
    expectRefused(good + '=', /corrupt/);
    expectRefused(good.slice(0, 10) + '+/' + good.slice(12), /corrupt/);
  });

  it('refuses huge lengths before any work, and compression bombs', () => {
    // 3 MB of valid base64url: refused for its length, not decoded (that would say corrupt).
    const long = 'h1.' + 'A'.repeat(3 * 1024 * 1024);
    expectRefused(long, /too long/);
    // 20 MB of JSON in under 100 KB: the inflate stops at the limit and says so.
    const bomb = rawLink('{"design":{"name":"' + 'a'.repeat(20 * 1024 * 1024) + '"}}');
    expect(bomb.length).toBeLessThan(100_000);
    expectRefused(bomb, /unpacks to more than/);
    expectRefused(rawLink(payload({ name: 'x'.repeat(20_000) })), /at most 10000/);
    expectRefused(rawLink(payload({ degree: 1e9 })), /degree/);
    expectRefused(rawLink(payload({ samples: 1e12 })), /samples/);
    expectRefused(
      rawLink(
        JSON.stringify({ design: {}, history: [[{ field: 'force', op: 'reset' }, [1e300]]] }),
      ),
      /integer|range/,
    );
  });

  it('refuses NaN and infinities', () => {
    expectRefused(rawLink('{"design":{"lambda":NaN},"history":[]}'), /not valid JSON/);
    expectRefused(rawLink('{"design":{"lambda":1e999},"history":[]}'), /lambda: not a finite/);
    expectRefused(rawLink(payload({ body: { mass: -1 } })), /body.mass/);
  });

  it('refuses deep nesting', () => {
    const deep = '['.repeat(5000) + ']'.repeat(5000);
    expectRefused(rawLink(`{"design":{"x":${deep}},"history":[]}`), /nested/);
  });

  it('refuses script and markup in strings, and meshes that are URLs', () => {
    expectRefused(rawLink(payload({ name: '<script>alert(1)</script>' })), /markup/);
    expectRefused(rawLink(payload({ name: '<img src=x onerror=alert(1)>' })), /markup/);
    expectRefused(rawLink(payload({ extra: { '<b>': 1 } })), /markup/);
    expectRefused(rawLink(payload({ name: 'line\nbreak' })), /control/);
    expectRefused(rawLink(payload({ body: { mesh: 'javascript:alert(1)' } })), /mesh/);
    expectRefused(rawLink(payload({ body: { mesh: 'https://evil.example/x.obj' } })), /mesh/);
    expectRefused(rawLink(payload({ body: { mesh: 'preset:nothing' } })), /unknown preset/);
    expect(() => encodeLink({ ...goldenDesign(), name: '<b>bold</b>' })).toThrow(/markup/);
  });

  it('refuses payloads of the wrong shape', () => {
    expectRefused(rawLink('[]'), /no design object/);
    expectRefused(rawLink('{"design":{},"history":[],"eval":"alert(1)"}'), /unknown key/);
    expectRefused(rawLink('{"design":{},"history":{}}'), /history/);
    expectRefused(rawLink('{"design":{},"history":[[{}]]}'), /history\[0\]/);
    expectRefused(
      rawLink('{"design":{},"history":[],"originPreset":{"name":"leaf","fingerprint":"x"}}'),
      /originPreset/,
    );
    expectRefused(rawLink('{"design":{"force":{"coefficients":[]}},"history":[]}'), /coefficients/);
    expectRefused(rawLink('{"design":{},"history":[],"cursor":3}'), /cursor/);
    // A `__proto__` key is plain data (kept as an unknown key), never a prototype.
    decodeLink(rawLink('{"design":{"__proto__":{"polluted":1}},"history":[]}'));
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });
});

describe('10 000 mutated links', () => {
  it('never throw, and always end in a design or a message', () => {
    const sources = [encodeLink(goldenDesign()), presetLink()];
    let opened = 0;
    let refused = 0;
    mutatedLinks(sources, 10_000, 987654321).forEach((text, n) => {
      let result: ReturnType<typeof decodeLink>;
      try {
        result = decodeLink(text);
      } catch (error) {
        throw new Error(`decodeLink threw on mutation ${n}`, { cause: error });
      }
      if (result.ok) {
        opened++;
        expect(result.content.design.format).toBe('hedgehog-design');
      } else {
        refused++;
        expect(result.message).toMatch(/^This link cannot be opened: .+\.$/);
      }
    });
    expect(opened + refused).toBe(10_000);
    expect(refused).toBeGreaterThan(9_000);
  });
});
