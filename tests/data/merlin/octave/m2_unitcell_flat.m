% Makes tests/data/merlin/m2_unitcell_A_N5B8_flat_{history,angles}.csv: MERLIN2's N5B8 'auto'
% unit cell (m2_unitcell_A_N5B8_*) with ZeroBend = 'Flat', and, as the check that this driver is
% MERLIN2's run, the same with ZeroBend = 'AsIs' (uc_asis_*.csv, equal to
% m2_unitcell_A_N5B8_history.csv to its printed digits). The repository's files are uc_flat_*
% with a '#' header and a column-name line added. Run from an empty folder:
%   MERLIN2_DIR=/path/to/merlin2 octave-cli --no-gui /path/to/m2_unitcell_flat.m
% MERLIN2_DIR holds MERLIN2's .m files (ConfigMiura, PrepareData, GlobalK_fast_ver, FoldKe,
% Ogden, EnhancedLinear, SuperLinearBend); they are not in this repository.
addpath(getenv('MERLIN2_DIR')); addpath(fileparts(mfilename('fullpath')));
[Node,Panel,~] = ConfigMiura(1,1,60,2,2,30);
Supp=[1 1 1 1;3 0 0 1;7 0 1 1;9 0 0 1]; Load=[5 0 0 -0.75];
opt=struct('ModelType','N5B8','MaterCalib','auto','ModElastic',1e3,'Poisson',0.3,'Thickness',0.25,'LScaleFactor',2,'LoadType','Displacement','DispStep',150);
m2_run(Node, Panel, Supp, Load, opt, 'uc_asis', 15);
opt.ZeroBend = 'Flat';
m2_run(Node, Panel, Supp, Load, opt, 'uc_flat', 15);
