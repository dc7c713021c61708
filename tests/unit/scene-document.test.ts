// The editor's scene document (web/scene/scene-document.ts): every change one undo step, a
// drag previewed and committed as one step, a refused value (the reader's key path in the
// message) leaving the scene as it was; and the scene link (web/share/scene-link.ts): a
// pinned version-1 link keeps opening to the same scene, corrupt links give a message.
import { describe, expect, it } from 'vitest';

import type { Design } from '../../web/design/types.js';
import { defaultSceneFile, SceneDocument, withValue } from '../../web/scene/scene-document.js';
import type { SceneFile } from '../../web/scene/scene-document.js';
import { decodeLink } from '../../web/share/link.js';
import { decodeSceneLink, encodeSceneLink, sceneLinkUrl } from '../../web/share/scene-link.js';

import { smallDesign } from '../support/small-design.js';

/** The small design (tests/support/small-design.ts) named `name`, with two edits. */
function twoEdits(name = 'small leaf'): Design {
  return smallDesign({
    name,
    history: [
      { field: 'force', op: 'scale', indices: [1, 4, 7], weights: [1, 0.8765, 0.25], factor: 1.6 },
      { field: 'torque', op: 'rotate', indices: [0, 2], axis: [0, 0, 1], angle: 0.7 },
    ],
  });
}

function scene(): SceneFile {
  return defaultSceneFile([
    { design: twoEdits(), weight: 3 },
    { design: twoEdits('second'), weight: 1 },
  ]);
}

describe('the scene document', () => {
  it('makes every change one undo step, and undo/redo give the scenes back', () => {
    const doc = new SceneDocument(scene());
    const first = doc.committed;
    doc.change('count', (f) => withValue(f, 'count', 200));
    doc.change('wind', (f) => withValue(f, 'air.wind.0', 2.5));
    expect(doc.committed.count).toBe(200);
    expect(doc.committed.air.wind).toEqual([2.5, 0, 0]);
    expect(first.count).toBe(40); // the earlier state is not changed in place
    expect(doc.undo()).toBe(true);
    expect(doc.committed.air.wind).toEqual([1, 0, 0]);
    expect(doc.committed.count).toBe(200);
    expect(doc.undo()).toBe(true);
    expect(doc.committed).toBe(first);
    expect(doc.undo()).toBe(false);
    expect(doc.redo()).toBe(true);
    expect(doc.committed.count).toBe(200);
    // A new change after an undo drops the undone steps.
    doc.change('seed', (f) => withValue(f, 'seed', 9));
    expect(doc.canRedo).toBe(false);
    expect(doc.history().labels).toEqual(['new scene', 'count', 'seed']);
  });

  it('refuses a bad value with its key path and keeps the scene', () => {
    const doc = new SceneDocument(scene());
    const before = doc.committed;
    expect(() => doc.change('count', (f) => withValue(f, 'count', 9000))).toThrow(
      /^count: 9000 objects, more than 5000/,
    );
    expect(() => doc.change('y', (f) => withValue(f, 'emitter.center.1', 0.1))).toThrow(
      /^emitter: reaches down to y = -0.15 m, at or under the ground/,
    );
    expect(() => doc.change('tilt', (f) => withValue(f, 'variation.tilt', 200))).toThrow(
      /^variation\.tilt: 200 is out of range/,
    );
    expect(() => doc.change('w', (f) => withValue(f, 'designs.0.weight', 0))).toThrow(
      /^designs\[0\]\.weight/,
    );
    expect(doc.committed).toBe(before);
    expect(doc.canUndo).toBe(false);
  });

  it('previews a drag without a step and commits it as one', () => {
    const doc = new SceneDocument(scene());
    const seen: boolean[] = [];
    doc.onChange((_, committed) => seen.push(committed));
    for (const x of [0.5, 1, 1.5]) {
      doc.change('emitter', (f) => withValue(f, 'emitter.center.0', x), true);
    }
    expect(doc.file.emitter.center[0]).toBe(1.5);
    expect(doc.committed.emitter.center[0]).toBe(0);
    doc.change('moved the emitter', (f) => withValue(f, 'emitter.center.0', 1.5));
    expect(doc.history().labels).toEqual(['new scene', 'moved the emitter']);
    expect(seen).toEqual([false, false, false, true]);
    doc.undo();
    expect(doc.file.emitter.center[0]).toBe(0);
  });

  it('changes the emitter shape keeping its centre and extent', () => {
    const doc = new SceneDocument(scene());
    doc.change('shape', (f) => withValue(f, 'emitter.shape', 'disk'));
    expect(doc.committed.emitter).toEqual({
      shape: 'disk',
      center: [0, 3, 0],
      radius: 1,
      horizontal: true,
    });
  });

  it('holds the settings of a scene without designs yet', () => {
    const doc = new SceneDocument();
    doc.change('count', (f) => withValue(f, 'count', 10));
    expect(doc.committed.designs).toEqual([]);
    expect(() => doc.change('count', (f) => withValue(f, 'count', 0))).toThrow(/^count/);
  });
});

/**
 * Version 1 of the scene link pinned: this text must keep opening to scene() in every later
 * Hedgehog (a new compressor may encode other bytes; the decode must not change).
 */
const GOLDEN =
  'h1.XVPXkqNIEPwXPUsTgIRA-4YRHiScMBMbBDRWeCfMxPz7obndiIt7667Mqszqrvra9SCqot2vr11cd6U_7H7t0' +
  'ihMorRODv9C-90r6vqsrna_4P2u8suN_Sdrv4vKbBii7p3fp37zhoJ63oAN_4l_QvvjHvq93_XZuqGfyB76QPfI7' +
  '--NUo_VpneC9rsuKiK_f-Mb_U2OovBH7uV3mT_8iH_thqzY-MeNv_jTBuPbqW-yf40NaVdvQegD-asFfcDoJuNnP' +
  '_bCqOqzYdm4HwiC7ndTVm0Sn_Ae-rGXjP1We-vir3K2-f-T8fm2vBXeaIH_kwV9QD9NbOWTbmtji21ewrH74xXf7' +
  '-Kmf3vdGGHUZ0m13T6_dkVW5e8nhj-ChyQFvZxc78sje96EXoHwsrp5tRZLKQTLHKXKYpg2Lf70jglDc8Xj0rNEL' +
  'GP9ajN594pqGYGPLhS0Edm5T-FSIHipYxpo5rDhbuJpbJOnQr9MXcOgqmOWY5NxU3dbgKaFjRFfAv0Ez0vTVvGAa' +
  '4jTVVnAekGF00YOhb7EW_WNUdgxZ9NGRGmS8QRSA0rnsTEBWwc0p11FWGGo8Zy1nn0DXTSQsGgB_I7QDWb7A_IgP' +
  'mTqYDhZ6lbk3E7kWBy1CzQkMXaDdBPhO-1kIWfJEg_yVCZnXsCHRJSplk9oORpNhVaSdOSZUxo1mM7SK9DysWCNg' +
  '5cFRKDYsTvjIZELDgYm3p9ExblUumRajsljaWleo5I2CUuIgbb0h3k1WFWBxWfvUqUr9KDvbSkX5VEw8fwh3nmru' +
  '6nrpcLFF5hTqVkJa-kMYSBfzEsfDVfwOYN8KC_uICiz7D2ooI3XZiwAcl1NT3TOYuKfjkURqqpY54QFsHTQUD7FR' +
  '41uE5lG1AsetESh2XyW0OyAvuCsAR0Bwozgc8wa6tMELJthMaizSHWglRN9VkjCkxGVBIDGLDdOrttqTVGWpO9F-' +
  'N7_f6BALSfMHbLhTKet4W6GwSFlccCYviTzzFMdBET2LidaTc_hWNHJUY7Qy7yMDancLk1jPo48Eo7q2oIkGYuT3' +
  'Awew1Km7bgQtMh1DdmTqXNipgQN3ZG3C2MSKqgWUHDECUXV-t6czkbWItKSo2WEceC0Ah6syJO0TJ069pLA6PCMk' +
  'QWssJa5zRIdJboCrugVphf9CVSqvYjSQ59aG66MMa3cmczH48rxc3wdlIe1FGInVOhW7xR1Ef6aHuoRHg6UYxFh6' +
  'WHOHCyN6zhGXN1yiHv2NLRMOX21qAqCnxRcp9WUwVRpAAhxWgzTbA7DDUC5WczJ9yJzlkg-givxWjrzfj2o557GU' +
  'zaYl5U2J1G1nOIyV_zxYt94l_DMZYwSQ8nLeVlcYFe1C0DXSIkfnViRrmPc8CSJtOiOsqinpg3KyNyjVhMEh8sER' +
  'r5zBy1Er55AuG18aEbWRMTViRtZudoD8BdoTHlGNYlAkL3WQux7JZVBzF8IL-8V_pygJrPQUvwk0ZhebEWfAo6oa' +
  'eL1eIGb5EgSXsUHKbqqgLlhKyKT79-GHkftxailZ9r_mST4-_f3Pw';

/** The small scene as encoded since its designs carry the contact keys (GOLDEN must still open). */
const GOLDEN_CONTACT =
  'h1.VVPZjqNIEPwXP5tWcRmYN4M5zGFsLmNaI8QNBgOGwhyt_vfFvTPS7ltVRmRGRKnya9NHSZ1sfn1t0qZ7BHDza5M' +
  'ncZbkTYb8C203r6Tri6be_EK3mzp4rOw_XdtN8iggTLp3f58H7RsKm2kFVvyn_gm2-Bb83m76YlnRT2wLPsgt9vt7p' +
  'TRDveoRYLvpkioJ-je-0t_kJIl_5F5BVwTwR_xrA4tq5eMrfw7GFabXU98W_xqDedesRfCB_dUCHyi5ygTFj704qfs' +
  'Cziv3A8PI7WYs6lXiE92CH3vZ0K-z1xR_lYvV_5-Oz7fldfBKC4OfLvABfkKs47NujbHWVi_x0P3xSm83adu_va6MO' +
  'OmLrF5vn1-bqqjL9xOjH6GjsnfYZ8J5doq7PvUntIRLjYv4c0pFFlKHUc7GnggNt8IXmJmS5z6AzpMUwEfylU9lWAV' +
  'W2KeibsW3XqO0cQjaxZmineTq5_7ZjnWx2wXarLm5GfimgvmBadcoH6H6aNueibiOOZwjWveq_hUqp8pz-FTHh4VQk' +
  'aYHT61XCiFY-qwRxgy6RmT4bDMMek7mPh0HGqz33hMhscnwe1X34Hm3tGUpkJXkWaNQnAwHgMN0IEtjEUv7SBOiGHI' +
  'iekDimqWFRWN0F2pZo-nnXefo_vVydBjdSEI7s7JddkSx49VOFepoCgVM9x3owsY7wBGq2oMMBxSJlOoA4C4JwhnMB' +
  'NNkF2INHaFtjto1LzINVJvz_cbx1KSwdM-9onoaTwh-mDGzTBVx9LJLwEnGQT9EcYYnNKwpaW9xLomprJSdULwh4R2' +
  'yWJ3nzExczhF1P8xIxvo4Jt4qkb_ZorHMe0Qm0YuhmN1LeQDFT2t1KF3CvSZX_6EWIK7TPn0IhDyrumvc6tYU-7jkM' +
  'VUWvTFpCTrimxlPnAqLqW7ueBeovfU06ThxAcnjBiHyPHHgyhl91XptzgRM6YLOAWv4KQcJUWbZkGMyYRrPA-X77Lh' +
  'u35gUWf7ele_t__-crFq9NgrqrKIYVcqqsUfbmbU8UzDjxS4fmoTNj-xZx7Uv9mxpO-Xiv7Rk0ZGSLwn9-jLd6G5gR' +
  '4cCrWg9RG_SXtowzRnJIUN5cbxTkQTqRT5aDcNbt1a_dReOK_Wz-myswxAIPJ04kHgad9TbmaflxLC3naAThjc5uVr' +
  'EFpc0D_uV0cdXc5vnLAwIEtnDalTBfjzINzjKjNpaQdnJzhIAqTSxsjyXXfsU7yxi8ovbOop91XVyGtvo5WQIPipNP' +
  'QN_AvJ-QNLn80aRdjlobanWaMBOOEt4kckWHXvZncwZBnucVuWLZ1InfjlfaeVKpj4I95R-MWWG6anGnOQpuzjNNZg' +
  'mx5Sc4gbEKReNOR-S-K5pFdkDlWlI5640xO6KiDQjQHHcC5ZB5ssY8yFCUZU2BTfP5RmZu6i91JsDLCXMFZ47jpDSX' +
  'oDZILmqn-WjsW_HicuAuG77ZOHPUjavEsljj_vOjwY6T3PJe4ZIiyhX3ZknxK443YD0ThVpYd9xXs5n8_S0pbBUqln' +
  'nT3Uexu6VAN1OZEz8uIOcdr6DhOksT1uyaH-xBjxVxcFB6SSRxPNsa_c0kCChSHujuzHNfbjrcn5g4td_fhr6_fv7H' +
  'w';

describe('a scene link', () => {
  it('is the pinned text for the small scene, and opens to it', () => {
    const link = encodeSceneLink(scene());
    expect(link).toBe(GOLDEN_CONTACT);
    const decoded = decodeSceneLink(sceneLinkUrl('https://example.org/hedgehog/', GOLDEN));
    if (!decoded.ok) throw new Error(decoded.message);
    const { designs, ...settings } = scene();
    expect(decoded.content.settings).toEqual(settings);
    expect(decoded.content.designs.map((d) => d.weight)).toEqual([3, 1]);
    decoded.content.designs.forEach((d, j) => {
      const inner = decodeLink(d.link);
      if (!inner.ok) throw new Error(inner.message);
      expect(inner.content.design.history).toEqual(designs[j].design.history);
      expect(inner.content.design.name).toBe(designs[j].design.name);
    });
  });

  it('gives a message for corrupt, cut or bad links', () => {
    const link = encodeSceneLink(scene());
    const cases: [string, RegExp][] = [
      ['h1.AAAA-not-a-scene', /corrupt/],
      [link.slice(0, link.length - 20), /cut short|corrupt/],
      ['h2.abc', /not a Hedgehog scene link/],
      ['#d=h1.abc', /holds no scene/],
    ];
    for (const [text, message] of cases) {
      const result = decodeSceneLink(text);
      expect(result.ok).toBe(false);
      if (!result.ok) expect(result.message).toMatch(message);
    }
    const bad = encodeSceneLink({ ...scene(), count: 9000 } as SceneFile);
    const result = decodeSceneLink(bad);
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.message).toMatch(/count: 9000 objects/);
  });
});
