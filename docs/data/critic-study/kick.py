import subprocess, re, statistics as st, sys
seeds = "1377755261482198639 1640965972155245578 1299487751751527983 3259265729188722334 524998409189535387 716958736977845175 4115408472860611378 8517627646046257127 5653316466152190542 1084554935200722452 8441044201578803470 3866540546424434619".split()
cfgs = {'old': ['agent.critic_step_coef=3e-2'], 'T': ['agent.critic_step_coef=3e-2','agent.critic.tail_gain_max=1'], 'c1e-2': ['agent.critic_step_coef=1e-2']}
for name, sets in cfgs.items():
    dws, ris, gs, solved = [], [], [], 0
    for s in seeds:
        out = subprocess.run(['./probe', '0.01', s] + sets, capture_output=True, text=True).stdout.splitlines()
        prev = None
        for line in out[:60]:
            m = re.search(r'g=([\d.]+).*max\|rint\|=([\d.e+-]+) wa=\(([-\d.]+),([-\d.]+)\)', line)
            fail = line.split()[2] == '0'
            w = (float(m.group(3)), float(m.group(4)))
            if prev is not None and fail:
                dws.append(((w[0]-prev[0])**2 + (w[1]-prev[1])**2) ** 0.5); ris.append(float(m.group(2))); gs.append(float(m.group(1)))
            prev = w
        solved += 1 if len(out) < 400 else 0
    q = lambda v, p: sorted(v)[int(p*(len(v)-1))]
    print(f"{name}: solved within 400 epochs {solved}/12; failing epochs {len(dws)}; |dw_actor| median {st.median(dws):.3f} p90 {q(dws,.9):.3f}; max|r_int| median {st.median(ris):.3f} p90 {q(ris,.9):.3f}; tail gain g median {st.median(gs):.2f} p90 {q(gs,.9):.2f}")
