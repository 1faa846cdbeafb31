% MERLIN2's GMiura_pointload.m (N5B8 'auto', E = 1e3, nu = 0.3, t = 0.25, LScaleFactor = 2; OBJ
% vertex 59 pushed 30 along -y in DispStep = 200 steps; supports 8 xyz, 2 yz, 59 xz) through
% m2_run.m: writes gmiura_history.csv and gmiura_angles.csv. GMiura_FreeformOri.obj carries no
% licence and is not in this repository (docs/merlin.md); run from a folder holding it:
%   MERLIN2_DIR=/path/to/merlin2 octave-cli --no-gui /path/to/m2_gmiura.m
% and compare with the studio's workflows/merlin2-gmiura.yaml run on the same file.
addpath(getenv('MERLIN2_DIR')); addpath(fileparts(mfilename('fullpath')));
[Node, Panel] = ReadOBJ('GMiura_FreeformOri.obj');
Supp = [8, 1, 1, 1; 2, 0, 1, 1; 59, 1, 0, 1];
Load = [59, 0, -30, 0];
opt = struct('ModelType','N5B8','MaterCalib','auto','ModElastic',1e3,'Poisson',0.3,'Thickness',0.25, ...
             'LScaleFactor',2,'LoadType','Displacement','DispStep',200);
m2_run(Node, Panel, Supp, Load, opt, 'gmiura', 3*59-1);
