import csv, sys, os
seed = sys.argv[1]; labels = sys.argv[2:]
def cell(label, algo, dt):
    f = f"docs/data/critic-study/s{seed}-{label}.trials.csv"
    if not os.path.exists(f): return "–"
    rs = [r for r in csv.DictReader(open(f)) if r['algo'] == algo and r['dt'] == dt]
    if len(rs) < 40: return "(running)"
    ok = [int(r['epochs_to_success']) for r in rs if r['success'] == '1']
    div = sum(r['outcome'] == 'diverged' for r in rs)
    slow = sum(1 for r in rs if r['outcome'] != 'diverged' and (r['success'] != '1' or int(r['epochs_to_success']) > 100))
    ok.sort()
    def pct(p):
        if not ok: return float('nan')
        x = p * (len(ok) - 1); i = int(x); f = x - i
        return ok[i] + (ok[min(i+1, len(ok)-1)] - ok[i]) * f
    n = lambda v: f"{v:.0f}" if v >= 100 else f"{v:g}"
    return f"{len(ok)}/{len(rs)}, {div}, {slow}, {n(pct(.5))}, {n(pct(.9))}"
print("| setting | dt 0.02 | dt 0.01 | dt 0.005 |")
print("|---|---|---|---|")
for lab in labels:
    algo = 'cac-nocritic' if lab.startswith('nocritic') else 'cac'
    src = 'c3e-2-old' if algo == 'cac-nocritic' else lab
    print(f"| {lab} | " + " | ".join(cell(src, algo, dt) for dt in ['0.02', '0.01', '0.005']) + " |")
